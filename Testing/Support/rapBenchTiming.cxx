#include "rapBenchTiming.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace rap
{
namespace test
{

double Seconds(const std::function<void()>& run)
{
  const auto start = std::chrono::steady_clock::now();
  run();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double MedianTime(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<double> TimeInterleaved(
  const std::function<void()>& baseline, std::vector<Candidate>& candidates, int repetitions)
{
  std::vector<double> baseTimes;
  for (int r = 0; r < repetitions; ++r)
  {
    const double base = Seconds(baseline);
    baseTimes.push_back(base);
    for (Candidate& c : candidates)
    {
      c.Times.push_back(Seconds(c.Run));
      c.Ratios.push_back(c.Times.back() / base);
    }
  }
  return baseTimes;
}

void PrintTimes(const std::string& baselineName, const std::vector<double>& baseTimes,
  const std::vector<Candidate>& candidates)
{
  std::printf("  %-58s %8.3f s   baseline\n", baselineName.c_str(), MedianTime(baseTimes));
  for (const Candidate& c : candidates)
  {
    std::printf(
      "  %-58s %8.3f s   %5.2fx\n", c.Name.c_str(), MedianTime(c.Times), MedianTime(c.Ratios));
  }
}

} // namespace test
} // namespace rap
