#include "signal/Fft.h"
#include "signal/FftPlanCache.h"

#include <fftw3.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace rotortwin::signal
{

namespace
{

enum class PlanKind
{
  RealForward,
  /// The same transform planned on SIMD-aligned arrays (no FFTW_UNALIGNED): about twice as
  /// fast, used when input and output have FFTW's alignment (fftw_alignment_of == 0).
  RealForwardAligned,
  RealInverse,
  ComplexForward,
  ComplexInverse
};

/// FFTW planning and plan destruction are not thread-safe; execution of an existing plan on
/// new arrays is. Plans are made with FFTW_ESTIMATE on scratch arrays of the right alignment
/// and kept in a cache bounded to kMaxPlans lengths (least recently used first out). A caller
/// holds a shared handle while it executes, so evicting a plan never frees one in use. At exit
/// the cache destroys its plans and returns FFTW's own tables (fftw_cleanup), so a leak checker
/// sees nothing of it.
class PlanCache
{
public:
  /// Distinct (kind, length) plans kept; an FFTW_ESTIMATE plan costs a few KB to a few hundred
  /// KB of twiddle tables, and re-planning an evicted length costs microseconds to milliseconds.
  static constexpr std::size_t kMaxPlans = kMaxCachedFftPlans;

  using Plan = std::shared_ptr<std::remove_pointer_t<fftw_plan>>;

  static PlanCache& instance()
  {
    static PlanCache cache;
    return cache;
  }

  /// Makes the planner state first, so that it is destroyed after the cache at exit.
  PlanCache() { planner(); }
  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;

  ~PlanCache()
  {
    std::vector<Plan> released;
    {
      std::lock_guard<std::mutex> lock(planner().mutex);
      for (auto& entry : m_plans)
        released.push_back(std::move(entry.second.plan));
      m_plans.clear();
    }
    released.clear(); // destroys every plan no caller still holds
    std::lock_guard<std::mutex> lock(planner().mutex);
    if (planner().livePlans == 0)
      fftw_cleanup();
  }

  Plan get(PlanKind kind, std::size_t n)
  {
    Plan evicted; // released after the lock below (its deleter takes the same lock)
    std::lock_guard<std::mutex> lock(planner().mutex);
    const auto key = std::make_pair(kind, n);
    ++m_clock;
    if (const auto it = m_plans.find(key); it != m_plans.end())
    {
      it->second.lastUse = m_clock;
      return it->second.plan;
    }
    if (m_plans.size() >= kMaxPlans)
    {
      auto oldest = m_plans.begin();
      for (auto it = m_plans.begin(); it != m_plans.end(); ++it)
        if (it->second.lastUse < oldest->second.lastUse)
          oldest = it;
      evicted = std::move(oldest->second.plan);
      m_plans.erase(oldest);
    }
    Plan plan(makePlan(kind, n),
              [](fftw_plan p)
              {
                std::lock_guard<std::mutex> destroyLock(planner().mutex);
                fftw_destroy_plan(p);
                --planner().livePlans;
              });
    ++planner().livePlans;
    m_plans.emplace(key, Entry{ plan, m_clock });
    return plan;
  }

  /// Plans now cached (for tests of the bound).
  std::size_t size()
  {
    std::lock_guard<std::mutex> lock(planner().mutex);
    return m_plans.size();
  }

private:
  struct Entry
  {
    Plan plan;
    std::uint64_t lastUse = 0;
  };

  /// The lock around FFTW's planner and the count of plans alive; outlives the cache, since a
  /// caller may drop its handle after the cache is gone.
  struct Planner
  {
    std::mutex mutex;
    std::size_t livePlans = 0;
  };
  static Planner& planner()
  {
    static Planner state;
    return state;
  }

  static fftw_plan makePlan(PlanKind kind, std::size_t n)
  {
    const int len = static_cast<int>(n);
    // Scratch arrays from fftw_malloc have the SIMD alignment; plans made on them work for
    // any array with the same alignment, and the execute calls below check it.
    double* r = fftw_alloc_real(n);
    fftw_complex* c = fftw_alloc_complex(n);
    fftw_complex* c2 = fftw_alloc_complex(n);
    fftw_plan plan = nullptr;
    switch (kind)
    {
      case PlanKind::RealForward:
        plan = fftw_plan_dft_r2c_1d(len, r, c, FFTW_ESTIMATE | FFTW_UNALIGNED);
        break;
      case PlanKind::RealForwardAligned:
        plan = fftw_plan_dft_r2c_1d(len, r, c, FFTW_ESTIMATE);
        break;
      case PlanKind::RealInverse:
        plan = fftw_plan_dft_c2r_1d(len, c, r, FFTW_ESTIMATE | FFTW_UNALIGNED);
        break;
      case PlanKind::ComplexForward:
        plan = fftw_plan_dft_1d(len, c, c2, FFTW_FORWARD, FFTW_ESTIMATE | FFTW_UNALIGNED);
        break;
      case PlanKind::ComplexInverse:
        plan = fftw_plan_dft_1d(len, c, c2, FFTW_BACKWARD, FFTW_ESTIMATE | FFTW_UNALIGNED);
        break;
    }
    fftw_free(r);
    fftw_free(c);
    fftw_free(c2);
    if (!plan)
      throw std::runtime_error("FFTW could not plan a transform of length " + std::to_string(n));
    return plan;
  }

  std::map<std::pair<PlanKind, std::size_t>, Entry> m_plans;
  std::uint64_t m_clock = 0;
  std::size_t m_livePlans = 0;
};

fftw_complex* asFftw(std::complex<double>* p)
{
  return reinterpret_cast<fftw_complex*>(p);
}

} // namespace

std::size_t cachedFftPlanCount()
{
  return PlanCache::instance().size();
}

void realFft(const double* x, std::size_t n, std::vector<std::complex<double>>& out)
{
  if (n == 0)
    throw std::invalid_argument("realFft: empty input");
  out.resize(n / 2 + 1);
  // An out-of-place r2c plan preserves its input (FFTW_PRESERVE_INPUT is the default for r2c),
  // so the const_cast does not let FFTW write to x. Arrays with FFTW's SIMD alignment (heap
  // blocks usually are) take the plan made for aligned arrays; any other pointer (a segment
  // inside a record) the plan that accepts every alignment.
  double* in = const_cast<double*>(x);
  const bool aligned =
    fftw_alignment_of(in) == 0 && fftw_alignment_of(reinterpret_cast<double*>(out.data())) == 0;
  fftw_execute_dft_r2c(PlanCache::instance()
                         .get(aligned ? PlanKind::RealForwardAligned : PlanKind::RealForward, n)
                         .get(),
                       in,
                       asFftw(out.data()));
}

std::vector<std::complex<double>> realFft(const std::vector<double>& x)
{
  std::vector<std::complex<double>> out;
  realFft(x.data(), x.size(), out);
  return out;
}

std::vector<double> inverseRealFft(const std::vector<std::complex<double>>& spectrum, std::size_t n)
{
  if (n == 0 || spectrum.size() != n / 2 + 1)
    throw std::invalid_argument("inverseRealFft: spectrum must have n/2 + 1 bins");
  std::vector<std::complex<double>> in = spectrum; // c2r destroys its input
  std::vector<double> out(n);
  fftw_execute_dft_c2r(
    PlanCache::instance().get(PlanKind::RealInverse, n).get(), asFftw(in.data()), out.data());
  const double scale = 1.0 / static_cast<double>(n);
  for (auto& v : out)
    v *= scale;
  return out;
}

std::vector<std::complex<double>> complexFft(const std::vector<std::complex<double>>& x)
{
  if (x.empty())
    throw std::invalid_argument("complexFft: empty input");
  std::vector<std::complex<double>> in = x, out(x.size());
  fftw_execute_dft(PlanCache::instance().get(PlanKind::ComplexForward, x.size()).get(),
                   asFftw(in.data()),
                   asFftw(out.data()));
  return out;
}

std::vector<std::complex<double>> inverseComplexFft(const std::vector<std::complex<double>>& x)
{
  if (x.empty())
    throw std::invalid_argument("inverseComplexFft: empty input");
  std::vector<std::complex<double>> in = x, out(x.size());
  fftw_execute_dft(PlanCache::instance().get(PlanKind::ComplexInverse, x.size()).get(),
                   asFftw(in.data()),
                   asFftw(out.data()));
  const double scale = 1.0 / static_cast<double>(x.size());
  for (auto& v : out)
    v *= scale;
  return out;
}

void complexFftInPlace(std::complex<double>* data, std::size_t n, bool inverse)
{
  if (n == 0)
    throw std::invalid_argument("complexFftInPlace: empty input");
  // The cached plans are out-of-place; FFTW's new-array execute requires the same in-place-ness
  // as the plan, so go through a scratch buffer.
  std::vector<std::complex<double>> out(n);
  fftw_execute_dft(PlanCache::instance()
                     .get(inverse ? PlanKind::ComplexInverse : PlanKind::ComplexForward, n)
                     .get(),
                   asFftw(data),
                   asFftw(out.data()));
  if (inverse)
  {
    const double scale = 1.0 / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i)
      data[i] = out[i] * scale;
  }
  else
    std::copy(out.begin(), out.end(), data);
}

namespace
{
bool isFastLength(std::size_t n)
{
  for (std::size_t p : { 2u, 3u, 5u })
    while (n % p == 0)
      n /= p;
  return n == 1;
}
} // namespace

std::size_t nextFastLength(std::size_t n)
{
  if (n <= 1)
    return 1;
  while (!isFastLength(n))
    ++n;
  return n;
}

std::size_t previousFastLength(std::size_t n)
{
  if (n <= 1)
    return 1;
  while (!isFastLength(n))
    --n;
  return n;
}

} // namespace rotortwin::signal
