// How much memory a run of the chain needs, estimated from its sizes before any work, and the
// verdict against what the machine has: the one place the size limits are decided (`run`
// through its filters, the filters in ParaView, `check --mesh`). A run that cannot fit stops
// at once with one line saying what it would need, instead of being killed for memory after
// minutes. The estimate's terms and their constants are measured against peak resident memory
// in Testing/MEASUREMENTS.md (memory estimate).
#pragma once

#include <array>
#include <string>

namespace pillow
{

struct RunSize
{
  double vertices = 0;                  // of the tet mesh (or of the surface, before TetGen)
  double tets = 0;                      // of the tet mesh (0: not meshed yet)
  std::array<int, 4> grid{ 0, 0, 0, 0 }; // M,N,K,L; all 0: the default grid from the vertices
  int degree = 3;
  int blocks = 7; // solids of the layout: 7 pillow, 1 single, more polycube; 0: the mesh only
};

/// The control points of all solids of a run of this size (the default grid where none is set).
double runControlPoints(const RunSize& size);

/// The peak memory of the run's process (pvbatch with the plugin), in bytes.
double runMemoryBytes(const RunSize& size);

/// Empty where the run fits into `available` bytes; else one line: what it needs, what there
/// is, and the sizes supported.
std::string runMemoryShortfall(const RunSize& size, double available);

/// The same against this machine's available memory (AvailableMemory.h).
std::string runMemoryShortfall(const RunSize& size);

} // namespace pillow
