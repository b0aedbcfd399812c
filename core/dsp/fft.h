#pragma once
// Real-to-complex / complex-to-real FFTs and the DCT-I on FFTW. Plans are made once per size in
// the process and shared (the last few sizes are kept): each object has its own buffers and
// executes the shared plan on them. Planning goes through one mutex because FFTW's planner is
// not thread-safe; execution is, so objects may live on different threads.
#include <complex>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace rb::dsp {

using Complex = std::complex<double>;

// Smallest n' >= n whose prime factors are 2, 3, 5 and 7 (fast for FFTW).
std::size_t fastFftLength(std::size_t n);

// n/2+1 bins, aligned as the plans need (as their own buffers are), and never zero-filled (a
// spectrum of a million points is written once, by the transform, instead of three times).
class SpectrumBuffer {
 public:
  SpectrumBuffer() = default;
  std::span<Complex> span() { return {data_.get(), size_}; }
  std::span<const Complex> span() const { return {data_.get(), size_}; }
  std::size_t size() const { return size_; }
  void resize(std::size_t bins);  // contents are unspecified afterwards

 private:
  struct Free {
    void operator()(Complex* p) const;
  };
  std::unique_ptr<Complex, Free> data_;
  std::size_t size_ = 0;
};

class RealFft {
 public:
  // n : transform length, n >= 2
  explicit RealFft(std::size_t n);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  std::size_t size() const { return n_; }
  std::size_t spectrumSize() const { return n_ / 2 + 1; }

  // in.size() <= n; the rest is zero-padded. out gets n/2+1 bins.
  void forward(std::span<const double> in, std::vector<Complex>& out);
  // The same straight into `out` (resized to n/2+1), with `offset` subtracted from every
  // sample on the way in (a mean, for covariances): no copies of the input or the spectrum.
  // With `valid` (empty, or one flag per input sample) samples flagged 0 enter as 0 (gaps).
  void forward(std::span<const double> in, SpectrumBuffer& out, double offset = 0.0,
               std::span<const std::uint8_t> valid = {});
  // The transform of what the caller wrote into realBuffer() (all n samples), into `out`.
  void forwardOfRealBuffer(SpectrumBuffer& out);
  // in.size() == n/2+1. out gets n samples, unnormalised (scaled by n).
  void inverse(std::span<const Complex> in, std::vector<double>& out);

  // Zero-copy use of the plan's own buffers (large records: no n-sized copies or allocations):
  // fill spectrumBuffer(), executeInverse(), read realBuffer() (n samples, scaled by n).
  std::span<double> realBuffer();
  std::span<Complex> spectrumBuffer();
  void executeInverse();

 private:
  struct Plans;
  void executeForward(double (*out)[2]);
  void planInverse();
  double (*ownSpectrum())[2];
  std::size_t n_;
  std::unique_ptr<Plans> plans_;
};

// Type-I discrete cosine transform of n+1 points (FFTW's REDFT00, computed by a real FFT of 2n):
// Y_j = X_0 + (-1)^j X_n + 2 sum_{k=1}^{n-1} X_k cos(pi j k / n).
class CosineTransform {
 public:
  explicit CosineTransform(std::size_t pointCount);
  ~CosineTransform();
  CosineTransform(const CosineTransform&) = delete;
  CosineTransform& operator=(const CosineTransform&) = delete;

  void execute(std::span<const double> in, std::vector<double>& out);

 private:
  struct Plan;
  std::size_t points_;
  std::unique_ptr<Plan> plan_;
};

}  // namespace rb::dsp
