#include "dsp/fft.h"

#include <fftw3.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "dsp/error.h"
#include "dsp/huge_pages.h"

namespace rb::dsp {
namespace {

std::mutex& plannerMutex() {
  static std::mutex m;  // FFTW's planner is process-global and not thread-safe
  return m;
}

std::size_t roundUp(std::size_t n, std::size_t step) {
  return (n + step - 1) / step * step;
}

// Buffers for FFTW, SIMD-aligned, from malloc's heap (so free() releases them). Those of a few
// MB start on a 2 MB boundary and are offered huge pages (huge_pages.h).
template <typename T>
T* allocateBuffer(std::size_t count) {
  const std::size_t bytes = count * sizeof(T);
  if (bytes < 2 * kHugePageBytes)
    return static_cast<T*>(std::aligned_alloc(64, roundUp(bytes, 64)));
  const std::size_t size = roundUp(bytes, kHugePageBytes);
  void* p = std::aligned_alloc(kHugePageBytes, size);
  if (p) adviseHugePages(p, size);
  return static_cast<T*>(p);
}

bool hasOnlySmallFactors(std::size_t n) {
  for (std::size_t p : {2u, 3u, 5u, 7u}) {
    while (n % p == 0) n /= p;
  }
  return n == 1;
}

}  // namespace

std::size_t fastFftLength(std::size_t n) {
  if (n <= 2) return 2;
  while (!hasOnlySmallFactors(n)) ++n;
  return n;
}

void SpectrumBuffer::Free::operator()(Complex* p) const {
  std::free(p);
}

void SpectrumBuffer::resize(std::size_t bins) {
  if (bins == size_) return;
  data_.reset(allocateBuffer<Complex>(bins));
  if (!data_) throw Error("SpectrumBuffer: out of memory");
  size_ = bins;
}

struct RealFft::Plans {
  double* real = nullptr;
  fftw_complex* spectrum = nullptr;
  fftw_plan forward = nullptr;
  fftw_plan inverse = nullptr;
  ~Plans() {
    std::lock_guard lock(plannerMutex());
    if (forward) fftw_destroy_plan(forward);
    if (inverse) fftw_destroy_plan(inverse);
    std::free(real);
    std::free(spectrum);
  }
};

RealFft::RealFft(std::size_t n) : n_(n), plans_(std::make_unique<Plans>()) {
  if (n < 2) throw Error("RealFft(): transform length must be at least 2");
  plans_->real = allocateBuffer<double>(n);
  plans_->spectrum = allocateBuffer<fftw_complex>(n / 2 + 1);
  if (!plans_->real || !plans_->spectrum) throw Error("RealFft(): out of memory");
  const int len = static_cast<int>(n);
  std::lock_guard lock(plannerMutex());
  plans_->forward = fftw_plan_dft_r2c_1d(len, plans_->real, plans_->spectrum, FFTW_ESTIMATE);
  plans_->inverse =
      fftw_plan_dft_c2r_1d(len, plans_->spectrum, plans_->real, FFTW_ESTIMATE | FFTW_DESTROY_INPUT);
  if (!plans_->forward || !plans_->inverse) throw Error("RealFft(): FFTW could not make a plan");
}

RealFft::~RealFft() = default;

void RealFft::forward(std::span<const double> in, std::vector<Complex>& out) {
  if (in.size() > n_) throw Error("RealFft::forward(): input longer than the transform");
  std::copy(in.begin(), in.end(), plans_->real);
  std::fill(plans_->real + in.size(), plans_->real + n_, 0.0);
  fftw_execute(plans_->forward);
  out.resize(spectrumSize());
  std::memcpy(static_cast<void*>(out.data()), plans_->spectrum, sizeof(Complex) * out.size());
}

void RealFft::forward(std::span<const double> in, SpectrumBuffer& out, double offset) {
  if (in.size() > n_) throw Error("RealFft::forward(): input longer than the transform");
  double* real = plans_->real;
  for (std::size_t i = 0; i < in.size(); ++i) real[i] = in[i] - offset;
  std::fill(real + in.size(), real + n_, 0.0);
  out.resize(spectrumSize());
  // FFTW's new-array execute: `out` comes from allocateBuffer, aligned as the plan's own.
  fftw_execute_dft_r2c(plans_->forward, real, reinterpret_cast<fftw_complex*>(out.span().data()));
}

void RealFft::inverse(std::span<const Complex> in, std::vector<double>& out) {
  if (in.size() != spectrumSize()) throw Error("RealFft::inverse(): spectrum size mismatch");
  std::memcpy(static_cast<void*>(plans_->spectrum), in.data(), sizeof(Complex) * in.size());
  fftw_execute(plans_->inverse);
  out.assign(plans_->real, plans_->real + n_);
}

std::span<double> RealFft::realBuffer() {
  return {plans_->real, n_};
}

std::span<Complex> RealFft::spectrumBuffer() {
  return {reinterpret_cast<Complex*>(plans_->spectrum), spectrumSize()};
}

void RealFft::executeInverse() {
  fftw_execute(plans_->inverse);
}

struct CosineTransform::Plan {
  double* in = nullptr;
  double* out = nullptr;
  fftw_plan plan = nullptr;
  ~Plan() {
    std::lock_guard lock(plannerMutex());
    if (plan) fftw_destroy_plan(plan);
    std::free(in);
    std::free(out);
  }
};

CosineTransform::CosineTransform(std::size_t pointCount)
    : points_(pointCount), plan_(std::make_unique<Plan>()) {
  if (pointCount < 2) throw Error("CosineTransform(): needs at least 2 points");
  plan_->in = allocateBuffer<double>(pointCount);
  plan_->out = allocateBuffer<double>(pointCount);
  if (!plan_->in || !plan_->out) throw Error("CosineTransform(): out of memory");
  std::lock_guard lock(plannerMutex());
  plan_->plan = fftw_plan_r2r_1d(static_cast<int>(pointCount), plan_->in, plan_->out, FFTW_REDFT00,
                                 FFTW_ESTIMATE);
  if (!plan_->plan) throw Error("CosineTransform(): FFTW could not make a plan");
}

CosineTransform::~CosineTransform() = default;

void CosineTransform::execute(std::span<const double> in, std::vector<double>& out) {
  if (in.size() != points_) throw Error("CosineTransform::execute(): size mismatch");
  std::copy(in.begin(), in.end(), plan_->in);
  fftw_execute(plan_->plan);
  out.assign(plan_->out, plan_->out + points_);
}

}  // namespace rb::dsp
