#include "mesh/MeshValidation.h"

#include "base/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pillow
{

namespace
{
std::string num(double x)
{
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}
} // namespace

double tetVolume(const TetMesh& mesh, int t)
{
  const Eigen::RowVector3d a = mesh.vertices.row(mesh.tets(t, 0));
  const Eigen::RowVector3d b = mesh.vertices.row(mesh.tets(t, 1)) - a;
  const Eigen::RowVector3d c = mesh.vertices.row(mesh.tets(t, 2)) - a;
  const Eigen::RowVector3d d = mesh.vertices.row(mesh.tets(t, 3)) - a;
  return b.dot(c.cross(d)) / 6.0;
}

ValidationResult validateClosedSurface(
  const TriMesh& surface, const std::string& what, const Eigen::VectorXi& vertexIds)
{
  auto name = [&](int v) { return std::to_string(vertexIds.size() > 0 ? vertexIds(v) : v); };
  const int nf = static_cast<int>(surface.triangles.rows());
  if (nf == 0)
    return ValidationResult::failed(what + " has no triangles");

  // Undirected edges with the triangle and direction of each use.
  struct Use
  {
    int a, b, tri;
    bool forward; // the triangle traverses the edge from a to b (a < b)
  };
  std::vector<Use> uses;
  uses.reserve(3 * static_cast<size_t>(nf));
  for (int t = 0; t < nf; ++t)
    for (int c = 0; c < 3; ++c)
    {
      const int p = surface.triangles(t, c), q = surface.triangles(t, (c + 1) % 3);
      uses.push_back({ std::min(p, q), std::max(p, q), t, p < q });
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.tri < y.tri);
  });

  // Corners (t, c) around a vertex joined through the shared edges: one set per fan.
  auto corner = [&](int t, int v) {
    for (int c = 0; c < 3; ++c)
      if (surface.triangles(t, c) == v)
        return 3 * t + c;
    return -1;
  };
  UnionFind fans(3 * nf), parts(nf);
  int edges = 0;
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].a == uses[i].a && uses[j].b == uses[i].b)
      ++j;
    const Use& u = uses[i];
    const std::string edge = "edge between vertices " + name(u.a) + " and " + name(u.b);
    if (j - i == 1)
      return ValidationResult::failed(what + " is not closed: " + edge + " belongs to one triangle only");
    if (j - i > 2)
      return ValidationResult::failed(what + " is non-manifold: " + edge + " is shared by " + std::to_string(j - i) +
        " triangles");
    const Use& w = uses[i + 1];
    if (u.forward == w.forward)
      return ValidationResult::failed(what + " is not consistently oriented at the " + edge);
    fans.unite(corner(u.tri, u.a), corner(w.tri, u.a));
    fans.unite(corner(u.tri, u.b), corner(w.tri, u.b));
    parts.unite(u.tri, w.tri);
    ++edges;
    i = j;
  }

  // A vertex whose corners form two or more fans is a pinch point.
  std::vector<int> fanOf(surface.vertices.rows(), -1);
  int vertices = 0;
  for (int t = 0; t < nf; ++t)
    for (int c = 0; c < 3; ++c)
    {
      const int v = surface.triangles(t, c);
      const int f = fans.find(3 * t + c);
      if (fanOf[v] < 0)
      {
        fanOf[v] = f;
        ++vertices;
      }
      else if (fanOf[v] != f)
        return ValidationResult::failed(what + " is non-manifold at vertex " + name(v) +
          " (two surface sheets meet there)");
    }

  int components = 0;
  parts.labels(components);
  if (components > 1)
    return ValidationResult::failed(what + " has " + std::to_string(components) + " connected components (need 1" +
      (what == "boundary" ? "; a cavity inside the solid?)" : ")"));

  const int chi = vertices - edges + nf;
  if (chi != 2)
  {
    const int genus = (2 - chi) / 2;
    return ValidationResult::failed(what + " has genus " + std::to_string(genus) + " (Euler characteristic " +
      std::to_string(chi) + "; need genus 0, a solid without holes through it)");
  }
  return {};
}

ValidationResult validateTetMesh(const TetMesh& mesh, const TetValidationOptions& options)
{
  const int nt = static_cast<int>(mesh.tets.rows());
  const int nv = static_cast<int>(mesh.vertices.rows());
  if (nt == 0 || nv == 0)
    return ValidationResult::failed("input has no tetrahedra");

  std::vector<char> used(nv, 0);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 4; ++k)
    {
      const int v = mesh.tets(t, k);
      if (v < 0 || v >= nv)
        return ValidationResult::failed("tet " + std::to_string(t) + " references vertex " + std::to_string(v) +
          ", but the mesh has " + std::to_string(nv) + " vertices");
      for (int l = 0; l < k; ++l)
        if (mesh.tets(t, l) == v)
          return ValidationResult::failed("tet " + std::to_string(t) + " is degenerate (vertex " + std::to_string(v) +
            " appears twice)");
      used[v] = 1;
    }
  for (int v = 0; v < nv; ++v)
    if (used[v] && !mesh.vertices.row(v).allFinite())
      return ValidationResult::failed("vertex " + std::to_string(v) + " has " +
        (mesh.vertices.row(v).hasNaN() ? "a NaN" : "an infinite") + " coordinate");

  // Orientation and flatness, relative to the mean tet size so the check is scale-free.
  Eigen::VectorXd vol(nt);
  for (int t = 0; t < nt; ++t)
    vol(t) = tetVolume(mesh, t);
  const double flat = options.degenerateRelVolume * vol.cwiseAbs().mean();
  int firstFlat = -1, flats = 0, firstPos = -1, firstNeg = -1, pos = 0, neg = 0;
  for (int t = 0; t < nt; ++t)
  {
    if (std::abs(vol(t)) <= flat)
    {
      flats++;
      if (firstFlat < 0)
        firstFlat = t;
    }
    else if (vol(t) > 0)
    {
      pos++;
      if (firstPos < 0)
        firstPos = t;
    }
    else
    {
      neg++;
      if (firstNeg < 0)
        firstNeg = t;
    }
  }
  if (flats > 0)
    return ValidationResult::failed("tet " + std::to_string(firstFlat) + " is degenerate (flat, volume " +
      num(vol(firstFlat)) + "); " + std::to_string(flats) + " of " + std::to_string(nt) +
      " tets are degenerate");
  if (pos > 0 && neg > 0)
  {
    // The minority orientation is the inverted one.
    const int first = neg <= pos ? firstNeg : firstPos;
    return ValidationResult::failed("tet " + std::to_string(first) + " is inverted (volume " + num(vol(first)) +
      "); " + std::to_string(std::min(pos, neg)) + " of " + std::to_string(nt) +
      " tets are inverted");
  }

  // Face sharing: components through faces; a face in 3+ tets is non-manifold.
  const std::vector<TetFace> faces = sortedTetFaces(mesh);
  UnionFind parts(nt);
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].sorted == faces[i].sorted)
      ++j;
    if (j - i > 2)
    {
      const auto& f = faces[i].sorted;
      return ValidationResult::failed("face (" + std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " +
        std::to_string(f[2]) + ") is shared by " + std::to_string(j - i) +
        " tets (duplicated or overlapping tets)");
    }
    if (j - i == 2)
      parts.unite(faces[i].tet, faces[i + 1].tet);
    i = j;
  }
  int components = 0;
  const std::vector<int> label = parts.labels(components);
  if (components > 1)
  {
    std::string message = "input has " + std::to_string(components) +
      " connected components (need 1)";
    std::vector<int> labelOf(nv, -1);
    for (int t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k)
      {
        int& l = labelOf[mesh.tets(t, k)];
        if (l >= 0 && l != label[t])
          return ValidationResult::failed(message + "; they touch only at vertex " + std::to_string(mesh.tets(t, k)) +
            " (non-manifold)");
        l = label[t];
      }
    return ValidationResult::failed(message);
  }

  // Boundary: flip to outward orientation first when every tet is negative.
  TetBoundary b = boundaryOfTetMesh(mesh);
  if (neg > 0)
    b.surface.triangles.col(1).swap(b.surface.triangles.col(2));
  ValidationResult r = validateClosedSurface(b.surface, "boundary", b.tetVertex);
  if (!r.ok)
    return r;
  r.allNegative = neg > 0;
  return r;
}

ValidationResult prepareTetMesh(const TetMesh& in, TetMesh& out, std::vector<int>& vertexMap,
  const TetValidationOptions& options)
{
  ValidationResult r = validateTetMesh(in, options);
  if (!r.ok)
    return r;
  std::vector<int> newId(in.vertices.rows(), -1);
  vertexMap.clear();
  out.tets.resize(in.tets.rows(), 4);
  for (Eigen::Index t = 0; t < in.tets.rows(); ++t)
    for (int k = 0; k < 4; ++k)
    {
      int& id = newId[in.tets(t, k)];
      if (id < 0)
      {
        id = static_cast<int>(vertexMap.size());
        vertexMap.push_back(in.tets(t, k));
      }
      out.tets(t, k) = id;
    }
  out.vertices.resize(static_cast<Eigen::Index>(vertexMap.size()), 3);
  for (size_t i = 0; i < vertexMap.size(); ++i)
    out.vertices.row(static_cast<Eigen::Index>(i)) = in.vertices.row(vertexMap[i]);
  if (vertexMap.size() < static_cast<size_t>(in.vertices.rows()))
    r.notes.push_back("removed " + std::to_string(in.vertices.rows() - vertexMap.size()) +
      " vertices not used by any tet");
  if (r.allNegative)
  {
    out.tets.col(1).swap(out.tets.col(2));
    r.notes.push_back("all " + std::to_string(in.tets.rows()) +
      " tets were negatively oriented; flipped them");
  }
  return r;
}

} // namespace pillow
