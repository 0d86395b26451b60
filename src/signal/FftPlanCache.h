#pragma once
/// The bound of the FFT plan cache behind signal/Fft.h. Plans are kept per transform kind and
/// length, at most kMaxCachedFftPlans of them (least recently used out); at exit the cache
/// destroys them and returns FFTW's own tables (fftw_cleanup), so nothing of it leaks.

#include <cstddef>

namespace rotortwin::signal
{

/// Most plans kept at once (one per transform kind and length).
inline constexpr std::size_t kMaxCachedFftPlans = 64;
/// Plans cached now (at most kMaxCachedFftPlans).
std::size_t cachedFftPlanCount();

} // namespace rotortwin::signal
