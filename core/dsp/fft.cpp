#include "dsp/fft.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <numbers>
#include <vector>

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
// MB start on a 2 MB boundary and are offered huge pages (huge_pages.h), unless the whole heap
// already is.
template <typename T>
T* allocateBuffer(std::size_t count) {
  const std::size_t bytes = count * sizeof(T);
  if (bytes < 2 * kHugePageBytes || heapOffersHugePagesFor(bytes))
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

namespace {

// FFTW plans, made once per kind and size and shared: execution with new arrays
// (fftw_execute_dft_*) is thread-safe, and planning a million points costs about as much as
// transforming them. The few most recent sizes are kept (a plan's twiddle tables are a few MB); a
// plan in use outlives its eviction through its shared_ptr.
struct SharedPlan {
  fftw_plan plan = nullptr;
  explicit SharedPlan(fftw_plan p) : plan(p) {}
  ~SharedPlan() {
    std::lock_guard lock(plannerMutex());
    fftw_destroy_plan(plan);
  }
  SharedPlan(const SharedPlan&) = delete;
  SharedPlan& operator=(const SharedPlan&) = delete;
};

enum class PlanKind { Forward, Inverse, HalfForward, HalfBackward };

// make(): plans with the caller's arrays, under the planner mutex (FFTW_ESTIMATE never writes
// them). nullptr when FFTW cannot plan.
template <typename Make>
std::shared_ptr<SharedPlan> cachedPlan(PlanKind kind, std::size_t n, Make make) {
  constexpr std::size_t kKept = 6;
  struct Entry {
    PlanKind kind;
    std::size_t n;
    std::shared_ptr<SharedPlan> plan;
  };
  static std::vector<Entry> cache;      // most recently used last
  std::shared_ptr<SharedPlan> evicted;  // destroyed after the lock is released (it takes it)
  std::lock_guard lock(plannerMutex());
  for (auto it = cache.begin(); it != cache.end(); ++it) {
    if (it->kind != kind || it->n != n) continue;
    std::rotate(it, it + 1, cache.end());
    return cache.back().plan;
  }
  const fftw_plan made = make();
  if (!made) return nullptr;
  auto plan = std::make_shared<SharedPlan>(made);
  cache.push_back({kind, n, plan});
  if (cache.size() > kKept) {
    evicted = std::move(cache.front().plan);
    cache.erase(cache.begin());
  }
  return plan;
}

// An even length from here on is transformed as a complex FFT of half the length and one pass
// (Oppenheim & Schafer, Discrete-Time Signal Processing, 3rd ed., problem 9.51): FFTW plans a
// complex DFT of n/2 about four times faster than an r2c of n (its twiddle tables for 1.13 M points
// took ~80 ms of an `analyze` run) and keeps half the tables.
constexpr std::size_t kHalfComplexFrom = 64;

// W^k = exp(-2 pi i k / n), k <= n/4, as a product of two tables of about sqrt(n/4) entries each
// (a few ulps, as FFTW's own twiddle tables of this kind).
class HalfTwiddles {
 public:
  explicit HalfTwiddles(std::size_t n) {
    const std::size_t count = n / 4 + 1;
    step_ = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
    const double unit = -2.0 * std::numbers::pi / static_cast<double>(n);
    fine_.resize(step_);
    for (std::size_t r = 0; r < step_; ++r)
      fine_[r] = std::polar(1.0, unit * static_cast<double>(r));
    coarse_.resize(count / step_ + 1);
    for (std::size_t q = 0; q < coarse_.size(); ++q)
      coarse_[q] = std::polar(1.0, unit * static_cast<double>(q * step_));
  }
  Complex at(std::size_t k) const { return coarse_[k / step_] * fine_[k % step_]; }

 private:
  std::size_t step_ = 1;
  std::vector<Complex> coarse_, fine_;
};

// From Z, the DFT of z_m = x_2m + i x_2m+1 (h = n/2 points, in out[0..h)), to X_k, k <= h:
// X_k = (Z_k + conj Z_h-k) / 2 + W^k (Z_k - conj Z_h-k) / 2i, in place by pairs k, h - k.
void unpackForward(Complex* out, std::size_t h, const HalfTwiddles& tw) {
  const Complex z0 = out[0];
  out[0] = {z0.real() + z0.imag(), 0.0};
  out[h] = {z0.real() - z0.imag(), 0.0};
  const Complex halfOverI(0.0, -0.5);
  for (std::size_t k = 1; 2 * k <= h; ++k) {
    const Complex a = out[k], b = out[h - k], w = tw.at(k);
    // W^(h-k) = -conj(W^k)
    out[h - k] = 0.5 * (b + std::conj(a)) - std::conj(w) * (halfOverI * (b - std::conj(a)));
    out[k] = 0.5 * (a + std::conj(b)) + w * (halfOverI * (a - std::conj(b)));
  }
}

// The inverse: from X_k, k <= h (imaginary parts of X_0, X_h ignored, as FFTW's c2r does), to
// 2 Z_k = (X_k + conj X_h-k) + i conj(W^k) (X_k - conj X_h-k), whose unnormalised inverse DFT of
// h points is n z_m: FFTW's c2r scaling.
void packInverse(Complex* s, std::size_t h, const HalfTwiddles& tw) {
  const double x0 = s[0].real(), xh = s[h].real();
  s[0] = {x0 + xh, x0 - xh};
  const Complex i(0.0, 1.0);
  for (std::size_t k = 1; 2 * k <= h; ++k) {
    const Complex a = s[k], b = s[h - k], w = tw.at(k);
    // conj(W^(h-k)) = -W^k
    s[h - k] = (b + std::conj(a)) - i * w * (b - std::conj(a));
    s[k] = (a + std::conj(b)) + i * std::conj(w) * (a - std::conj(b));
  }
}

}  // namespace

struct RealFft::Plans {
  double* real = nullptr;
  fftw_complex* spectrum = nullptr;
  std::shared_ptr<SharedPlan> forward, inverse;
  std::unique_ptr<HalfTwiddles> twiddles;  // set when transformed as a half-length complex FFT
  ~Plans() {
    std::free(real);
    std::free(spectrum);
  }
};

RealFft::RealFft(std::size_t n) : n_(n), plans_(std::make_unique<Plans>()) {
  if (n < 2) throw Error("RealFft(): transform length must be at least 2");
  plans_->real = allocateBuffer<double>(n);
  if (!plans_->real) throw Error("RealFft(): out of memory");
  const int len = static_cast<int>(n);
  double* real = plans_->real;
  // The spectrum buffer is made when first used (Welch's segments never use it); a new plan is
  // made with a stand-in, which FFTW_ESTIMATE does not touch.
  struct StandIn {
    fftw_complex* p = nullptr;
    ~StandIn() { std::free(p); }
  } standIn;
  const auto spectrum = [&] {
    if (!standIn.p) standIn.p = allocateBuffer<fftw_complex>(n / 2 + 1);
    if (!standIn.p) throw Error("RealFft(): out of memory");
    return standIn.p;
  };
  if (n % 2 == 0 && n >= kHalfComplexFrom) {
    const int half = static_cast<int>(n / 2);
    auto* packed = reinterpret_cast<fftw_complex*>(real);
    plans_->twiddles = std::make_unique<HalfTwiddles>(n);
    plans_->forward = cachedPlan(PlanKind::HalfForward, n, [&] {
      return fftw_plan_dft_1d(half, packed, spectrum(), FFTW_FORWARD, FFTW_ESTIMATE);
    });
  } else {
    plans_->forward = cachedPlan(PlanKind::Forward, n, [&] {
      return fftw_plan_dft_r2c_1d(len, real, spectrum(), FFTW_ESTIMATE);
    });
  }
  if (!plans_->forward) throw Error("RealFft(): FFTW could not make a plan");
}

// Planned when first needed: Welch's segments and the PSD's cosine transform never invert, and
// planning a few hundred thousand points of an awkward length takes milliseconds.
void RealFft::planInverse() {
  if (plans_->inverse) return;
  double* real = plans_->real;
  fftw_complex* spectrum = ownSpectrum();
  if (plans_->twiddles) {
    plans_->inverse = cachedPlan(PlanKind::HalfBackward, n_, [&] {
      return fftw_plan_dft_1d(static_cast<int>(n_ / 2), spectrum,
                              reinterpret_cast<fftw_complex*>(real), FFTW_BACKWARD, FFTW_ESTIMATE);
    });
  } else {
    plans_->inverse = cachedPlan(PlanKind::Inverse, n_, [&] {
      return fftw_plan_dft_c2r_1d(static_cast<int>(n_), spectrum, real,
                                  FFTW_ESTIMATE | FFTW_DESTROY_INPUT);
    });
  }
  if (!plans_->inverse) throw Error("RealFft: FFTW could not make an inverse plan");
}

fftw_complex* RealFft::ownSpectrum() {
  if (!plans_->spectrum) plans_->spectrum = allocateBuffer<fftw_complex>(spectrumSize());
  if (!plans_->spectrum) throw Error("RealFft: out of memory");
  return plans_->spectrum;
}

RealFft::~RealFft() = default;

void RealFft::executeForward(fftw_complex* out) {
  // Always the new-array execute: the shared plan was made with another object's arrays.
  if (plans_->twiddles) {
    fftw_execute_dft(plans_->forward->plan, reinterpret_cast<fftw_complex*>(plans_->real), out);
    unpackForward(reinterpret_cast<Complex*>(out), n_ / 2, *plans_->twiddles);
    return;
  }
  fftw_execute_dft_r2c(plans_->forward->plan, plans_->real, out);
}

void RealFft::forward(std::span<const double> in, std::vector<Complex>& out) {
  if (in.size() > n_) throw Error("RealFft::forward(): input longer than the transform");
  std::copy(in.begin(), in.end(), plans_->real);
  std::fill(plans_->real + in.size(), plans_->real + n_, 0.0);
  executeForward(ownSpectrum());
  out.resize(spectrumSize());
  std::memcpy(static_cast<void*>(out.data()), plans_->spectrum, sizeof(Complex) * out.size());
}

void RealFft::forward(std::span<const double> in, SpectrumBuffer& out, double offset,
                      std::span<const std::uint8_t> valid) {
  if (in.size() > n_) throw Error("RealFft::forward(): input longer than the transform");
  if (!valid.empty() && valid.size() != in.size())
    throw Error("RealFft::forward(): validity mask differs in length");
  double* real = plans_->real;
  if (valid.empty()) {
    for (std::size_t i = 0; i < in.size(); ++i) real[i] = in[i] - offset;
  } else {
    for (std::size_t i = 0; i < in.size(); ++i) real[i] = valid[i] ? in[i] - offset : 0.0;
  }
  std::fill(real + in.size(), real + n_, 0.0);
  out.resize(spectrumSize());
  // `out` comes from allocateBuffer, aligned as the plan's arrays.
  executeForward(reinterpret_cast<fftw_complex*>(out.span().data()));
}

void RealFft::forwardOfRealBuffer(SpectrumBuffer& out) {
  out.resize(spectrumSize());
  executeForward(reinterpret_cast<fftw_complex*>(out.span().data()));
}

void RealFft::inverse(std::span<const Complex> in, std::vector<double>& out) {
  if (in.size() != spectrumSize()) throw Error("RealFft::inverse(): spectrum size mismatch");
  std::memcpy(static_cast<void*>(ownSpectrum()), in.data(), sizeof(Complex) * in.size());
  executeInverse();
  out.assign(plans_->real, plans_->real + n_);
}

std::span<double> RealFft::realBuffer() {
  return {plans_->real, n_};
}

std::span<Complex> RealFft::spectrumBuffer() {
  return {reinterpret_cast<Complex*>(ownSpectrum()), spectrumSize()};
}

void RealFft::executeInverse() {
  planInverse();
  const fftw_plan plan = plans_->inverse->plan;
  if (plans_->twiddles) {
    packInverse(reinterpret_cast<Complex*>(ownSpectrum()), n_ / 2, *plans_->twiddles);
    fftw_execute_dft(plan, ownSpectrum(), reinterpret_cast<fftw_complex*>(plans_->real));
    return;
  }
  fftw_execute_dft_c2r(plan, ownSpectrum(), plans_->real);
}

// The DCT-I of n+1 points is the real part of the DFT of their even extension to 2n points: FFTW's
// own REDFT00 of an odd point count (the PSD's 2M+1) costs several times more to plan.
struct CosineTransform::Plan {
  explicit Plan(std::size_t points) : fft(2 * (points - 1)) {}
  RealFft fft;
  SpectrumBuffer spectrum;
};

CosineTransform::CosineTransform(std::size_t pointCount) : points_(pointCount) {
  if (pointCount < 2) throw Error("CosineTransform(): needs at least 2 points");
  plan_ = std::make_unique<Plan>(pointCount);
}

CosineTransform::~CosineTransform() = default;

void CosineTransform::execute(std::span<const double> in, std::vector<double>& out) {
  if (in.size() != points_) throw Error("CosineTransform::execute(): size mismatch");
  const std::size_t n = points_ - 1;
  const auto real = plan_->fft.realBuffer();
  std::copy(in.begin(), in.end(), real.begin());
  for (std::size_t k = 1; k < n; ++k) real[2 * n - k] = in[k];
  plan_->fft.forwardOfRealBuffer(plan_->spectrum);
  const auto spectrum = plan_->spectrum.span();
  out.resize(points_);
  for (std::size_t j = 0; j < points_; ++j) out[j] = spectrum[j].real();
}

}  // namespace rb::dsp
