// What a mesh file declares, read before any reader allocates for it: VTK's readers trust a
// header's counts (a .ply saying four billion vertices aborts in std::vector, a .vtu saying a
// billion points asks for gigabytes) and recurse on XML nesting (a deep .vtu overflows the
// stack). So a file is refused in one line where it declares more points or cells than its
// bytes can hold (truncated, or made to), where VTK XML nests deeper than any VTK file or has
// a document type declaration (entity tricks), or where a .ply or .vtk header is cut off. Formats with
// counts: .vtu .vtp (VTK XML), .vtk (legacy), .ply; others (.stl .obj: no counts) pass.
#pragma once

#include "fitting/RunMemory.h"

#include <string>

namespace pillow
{

struct MeshFileCounts
{
  double points = 0; // as declared (0 where the format declares none)
  double cells = 0;  // tets or cells of a volume mesh, polygons of a surface
  bool known = false; // the format declares counts
};

/// The counts the file at path declares; throws std::runtime_error (one line, without the
/// path) where it cannot hold them or its header is malformed.
MeshFileCounts readMeshFileCounts(const std::string& path);

/// Before any reader: the file's declared counts put into `run` (its vertices and tets) against
/// this machine's memory (fitting/RunMemory.h). Empty where the run fits; else one line: the
/// header's problem or the memory the run would need.
std::string meshFileShortfall(const std::string& path, RunSize run);

} // namespace pillow
