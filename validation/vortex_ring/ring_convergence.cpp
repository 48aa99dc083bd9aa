// Error of the sampled vortex ring against its exact solutions, for N = 16, 32, ... segments and
// both Biot-Savart methods, with the cost of one evaluation. Prints CSV to stdout:
//   case,delta_over_R,N,method,value,error,seconds
// case "axis": value = error = largest relative on-axis error (regularised closed form), seconds
//   for the 129 axis points; case "self_speed": value = the node speed U_N (m/s, R = Gamma = 1),
//   error = U_N / U - 1 against Gamma/(4 pi R)(ln(8R/delta) - 1), seconds for all N nodes.
// Usage: ring_convergence [--max-segments N (8192)] [--threads T (1)]
// One thread by default: the timings compare the two methods, and a second thread on a shared
// 2-core machine mostly adds noise.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <string_view>

#include "ring_cases.h"
#include "ring_exact.h"

namespace {

using wake::BiotSavartMethod;
using wake::ring_cases::RingCase;

// Seconds per call of `run`, repeated until 0.05 s have passed so small cases are resolvable.
double secondsPerCall(const std::function<void()>& run) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  int calls = 0;
  double elapsed = 0.0;
  do {
    run();
    ++calls;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  } while (elapsed < 0.05);
  return elapsed / calls;
}

void printRow(const char* name, const RingCase& c, double value, double error, double seconds) {
  std::printf("%s,%.3g,%zu,%s,%.12e,%.6e,%.6e\n", name, c.core_radius / c.radius, c.segments,
              std::string(wake::toString(c.options.method)).c_str(), value, error, seconds);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t max_segments = 8192;
  int threads = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view flag = argv[i];
    if (flag == "--max-segments") {
      max_segments = std::strtoul(argv[i + 1], nullptr, 10);
    } else if (flag == "--threads") {
      threads = std::atoi(argv[i + 1]);
    } else {
      std::fprintf(stderr, "usage: %s [--max-segments N] [--threads T]\n", argv[0]);
      return 2;
    }
  }

  std::printf("case,delta_over_R,N,method,value,error,seconds\n");
  for (BiotSavartMethod method : {BiotSavartMethod::kMidpoint, BiotSavartMethod::kExactSegment}) {
    RingCase c;
    c.core_radius = 0.1;
    c.options = {method, threads};
    for (c.segments = 16; c.segments <= std::min<std::size_t>(max_segments, 1024);
         c.segments *= 2) {
      double error = 0.0;
      const double seconds = secondsPerCall([&] { error = wake::ring_cases::axisError(c); });
      printRow("axis", c, error, error, seconds);
    }
    for (double core : {0.1, 0.03, 0.01}) {
      c.core_radius = core;
      const double exact = wake::ring_exact::selfInducedSpeed(c.circulation, c.radius, core);
      for (c.segments = 16; c.segments <= max_segments; c.segments *= 2) {
        double speed = 0.0;
        const double seconds = secondsPerCall([&] { speed = wake::ring_cases::nodeSpeed(c); });
        printRow("self_speed", c, speed, speed / exact - 1.0, seconds);
      }
    }
  }
  return 0;
}
