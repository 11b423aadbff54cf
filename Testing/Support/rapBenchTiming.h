// The benchmarks' interleaved timing: on a shared machine whose load drifts
// during a run, each repetition runs the baseline and then every candidate
// back to back, and the report gives the median time of each and the median
// of the per-repetition ratios to the baseline.
#ifndef rapBenchTiming_h
#define rapBenchTiming_h

#include <functional>
#include <string>
#include <vector>

namespace rap
{
namespace test
{

/** One timed row: what Run does, its times and its ratios to the baseline's. */
struct Candidate
{
  std::string Name;
  std::function<void()> Run;
  std::vector<double> Times;
  std::vector<double> Ratios;
};

/** Wall-clock seconds that run takes (steady clock). */
double Seconds(const std::function<void()>& run);

/** Median of values (copy); of an even count, the mean of the middle two. */
double MedianTime(std::vector<double> values);

/**
 * repetitions times: the baseline, then each candidate; returns the
 * baseline's times and adds each candidate's times and ratios.
 */
std::vector<double> TimeInterleaved(
  const std::function<void()>& baseline, std::vector<Candidate>& candidates, int repetitions);

/** The report's rows: the baseline's median, then each candidate's and its
 * median ratio. */
void PrintTimes(const std::string& baselineName, const std::vector<double>& baseTimes,
  const std::vector<Candidate>& candidates);

} // namespace test
} // namespace rap

#endif
