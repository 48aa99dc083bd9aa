// Memory that the tree summation of the Biot-Savart sums (vortex_tree.h) reuses between calls.
// A tree over 15 K segments needs about 4 MB of work space; taking fresh pages for it every step
// cost more than building the tree (page faults under this machine's hypervisor), so a caller
// that evaluates every step keeps one workspace (the wake stages do). Only capacity carries over
// between calls, never results; one workspace serves one call at a time.
#pragma once

#include <memory>

namespace wake {

class SummationWorkspace {
 public:
  SummationWorkspace();
  ~SummationWorkspace();
  SummationWorkspace(SummationWorkspace&&) noexcept;
  SummationWorkspace& operator=(SummationWorkspace&&) noexcept;

  struct Buffers;  // defined in vortex_tree.cpp
  Buffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace wake
