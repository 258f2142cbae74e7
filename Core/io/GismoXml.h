// G+Smo XML I/O of multi-patch trivariate B-spline solids: <Geometry type="TensorBSpline3">
// with <KnotVector degree=..>, <coefs geoDim="3"> (first index fastest) and a
// <MultiPatch parDim="3"> with <patches>, <interfaces> and <boundary>. Numbers are written with
// 17 significant digits, so a round trip is exact.
// Reading accepts what G+Smo writes and its hand-written data files: <patches> by id_range or
// id_index (patches are renumbered 0.. in that order), interface lines "p s p s" with or
// without the direction map and orientation flags (without: derived from the corners; the
// normal direction's entries always follow from the two sides, as in G+Smo), several
// <interfaces>/<boundary> elements, and files with geometries but no <MultiPatch> (all
// geometries in file order, topology by computeTopology). Everything else is an error
// naming the line: bad XML (Core/XmlTree.h), unknown geometry types, coefficient counts not
// matching the knot vectors, non-clamped or decreasing knots, NaN/inf, missing elements,
// unknown patch ids, a patch side listed twice.
#pragma once

#include "spline/MultiPatch.h"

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
