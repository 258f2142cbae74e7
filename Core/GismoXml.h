// G+Smo XML I/O of multi-patch trivariate B-spline solids: <Geometry type="TensorBSpline3">
// with <KnotVector degree=..>, <coefs geoDim="3"> (first index fastest) and a
// <MultiPatch parDim="3"> with <patches>, <interfaces> and <boundary>. Numbers are written with
// 17 significant digits, so a round trip is exact.
#pragma once

#include "MultiPatch.h"

#include <string>

namespace pillow
{

/// Parses G+Smo XML text; throws std::runtime_error with a one-line message on any error.
MultiPatch parseGismoXml(const std::string& text);

/// Reads a file (throws std::runtime_error naming the file and the problem).
MultiPatch readGismoXml(const std::string& path);

/// The multipatch as G+Smo XML text.
std::string formatGismoXml(const MultiPatch& mp);

/// Writes to path + ".tmp" and renames, so a failed write leaves no file that looks like a result.
void writeGismoXml(const MultiPatch& mp, const std::string& path);

} // namespace pillow
