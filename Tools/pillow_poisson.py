"""An isogeometric Poisson solve on G+Smo multipatch solids with G+Smo's Python bindings (pygismo):
-Δu = f with a manufactured solution u, Dirichlet data from u on every outer side, the patches
glued at their conforming interfaces (one global degree of freedom per pair of matching
interface functions, G+Smo's own DOF mapper), solved at successive uniform refinements of the
solids (knot insertion: the geometry stays the same, the basis is the solution's, isoparametric).
Prints per refinement the DOFs, the relative L2 error and its rate against the previous one.

pygismo 26.9 exposes no Poisson assembler, so the Galerkin system is assembled here in numpy on
pygismo's B-spline evaluation (the one-directional bases of each tensor-product patch), its DOF
mapper (gsMultiBasis, gsBoundaryConditions, createMapper) and solved with scipy (a dependency of
pygismo).

Used by `pillow check SOLIDS.xml --analysis` and by the test Testing/Iga/poisson_convergence.py.
Usage: pillow_poisson.py SOLIDS.xml [--refinements N]  (N: 0..5, default 2)
Bad input: one line "pillow: <file>: <problem>" on stderr and exit code 2.
"""
import argparse
import contextlib
import io
import math
import os
import sys

import numpy as np
import pygismo as gs
import scipy.sparse
import scipy.sparse.linalg


class AnalysisError(Exception):
    pass


@contextlib.contextmanager
def gismo_output_captured():
    """G+Smo writes its warnings to std::cout; keep them out of our output (read on failure)."""
    text = io.StringIO()
    with contextlib.redirect_stdout(text), contextlib.redirect_stderr(text), \
            gs.ostream_redirect(stdout=True, stderr=True):
        yield text


def read_solids(path):
    """The file's first MultiPatch of trivariate patches in 3D, with its interfaces and sides."""
    if not os.path.isfile(path):
        raise AnalysisError("no such file")
    mp = gs.core.gsMultiPatch()
    with gismo_output_captured() as said:
        try:
            found = gs.io.gsFileData(path).getFirst(mp)
        except RuntimeError as e:
            raise AnalysisError("not a G+Smo XML file (%s)" % e)
    if not found or mp.nPatches() == 0:
        problem = said.getvalue().strip().splitlines()
        raise AnalysisError("no G+Smo MultiPatch in the file"
                            + (" (%s)" % problem[0].replace("Warning: ", "") if problem else ""))
    if mp.domainDim() != 3 or mp.targetDim() != 3:
        raise AnalysisError("not trivariate solids in 3D (parametric dimension %d, geometric %d)"
                            % (mp.domainDim(), mp.targetDim()))
    if not mp.boundaries():
        raise AnalysisError("the MultiPatch lists no boundary sides")
    return mp


class ManufacturedSolution:
    """u = sin(πX) cos(πY) exp(Z) in the solids' box coordinates X = (x - centre) / h (h: half the
    box's largest extent), so every solids file gets the same waves per extent; -Δu = f."""

    def __init__(self, mp):
        points = np.vstack([np.asarray(mp.patch(p).coefs()) for p in range(mp.nPatches())])
        self.centre = (points.min(0) + points.max(0)) / 2  # the control points' box holds the solids
        self.h = (points.max(0) - points.min(0)).max() / 2

    def value(self, x):
        X = (x - self.centre) / self.h
        return np.sin(np.pi * X[..., 0]) * np.cos(np.pi * X[..., 1]) * np.exp(X[..., 2])

    def source(self, x):
        return (2 * np.pi ** 2 - 1) / self.h ** 2 * self.value(x)

    def expression(self):
        """u as a G+Smo function, the Dirichlet data the boundary conditions name."""
        c, h = self.centre, self.h
        return gs.core.gsFunctionExpr(
            "sin(%.17g*(x-%.17g))*cos(%.17g*(y-%.17g))*exp((z-%.17g)/%.17g)"
            % (math.pi / h, c[0], math.pi / h, c[1], c[2], h), 3)


def direction_rule(basis, points, end=None):
    """Along one parametric direction of a patch, per knot span: its Gauss nodes and weights, the
    first of the degree + 1 functions active there, and their values and derivatives at the nodes.
    `end` 0 or 1: the one node at that end of the knot vector, weight 1 (a side of the patch)."""
    knots = np.unique(np.asarray(basis.knots(0).get()))
    if end is None:
        x, w = np.polynomial.legendre.leggauss(points)
        half = (knots[1:] - knots[:-1])[:, None] / 2
        nodes, weights = knots[:-1, None] + half * (x + 1), half * w
    else:
        nodes, weights = np.array([[knots[-end]]]), np.ones((1, 1))
    values, derivatives = basis.evalAllDers(nodes.reshape(1, -1), 1, False)
    spans, count = nodes.shape
    first = np.asarray(basis.active(nodes.reshape(1, -1)))[0].reshape(spans, count)[:, 0]
    shape = (spans, count, -1)
    return weights, first, np.asarray(values).T.reshape(shape), np.asarray(derivatives).T.reshape(shape)


def tensor_product(u, v, w):
    """(E0, E1, q0, q1, q2, f0, f1, f2) from one direction's values (E0, q0, f0), the second's
    (E1, q1, f1) and the third's on one span (q2, f2)."""
    return (u[:, None, :, None, None, :, None, None] * v[None, :, None, :, None, None, :, None]
            * w[None, None, None, None, :, None, None, :])


def element_slabs(patch, points, side=None):
    """The quadrature of a patch (or, with `side` in G+Smo's 1..6, of that side) by slabs: all the
    elements of one knot span of the last direction at a time. Per slab: the elements' functions as
    patch-local indices (E, F), the weights (E, Q), the functions' values (E, Q, F) and parametric
    gradients (E, Q, F, 3), the points (E, Q, 3) and the Jacobians dx_i/du_j (E, Q, 3, 3)."""
    basis = patch.basis()
    coefs = np.asarray(patch.coefs())
    ends = [None] * 3
    if side is not None:
        ends[(side - 1) // 2] = (side - 1) % 2
    (w0, f0, n0, d0), (w1, f1, n1, d1), (w2s, f2s, n2s, d2s) = (
        direction_rule(basis.component(d), points, ends[d]) for d in range(3))
    size0, size1 = basis.component(0).size(), basis.component(1).size()
    a0, a1, a2 = (np.arange(n.shape[-1]) for n in (n0, n1, n2s))
    first = (f0[:, None, None, None, None] + a0[:, None, None]
             + size0 * (f1[:, None, None, None] + a1[:, None]))  # (E0, E1, f0, f1, f2) before the span's
    for w2, f2, n2, d2 in zip(w2s, f2s, n2s, d2s):
        E = len(f0) * len(f1)
        local = (first + size0 * size1 * (f2 + a2)).reshape(E, -1)
        weights = (w0[:, None, :, None, None] * w1[None, :, None, :, None] * w2).reshape(E, -1)
        shape = (E, weights.shape[1], local.shape[1])
        values = tensor_product(n0, n1, n2).reshape(shape)
        net = coefs[local]  # (E, F, 3)
        x = values @ net
        gradients = np.empty(shape + (3,))
        jacobians = np.empty(x.shape + (3,))
        for d, factors in enumerate([(d0, n1, n2), (n0, d1, n2), (n0, n1, d2)]):
            along = tensor_product(*factors).reshape(shape)
            gradients[..., d] = along
            jacobians[..., d] = along @ net
        yield local, weights, values, gradients, x, jacobians


def side_measure(jacobians, side):
    """The area element of a side: the norm of the cross product of its two tangents."""
    fixed = (side - 1) // 2
    a, b = [d for d in range(3) if d != fixed]
    return np.linalg.norm(np.cross(jacobians[..., a], jacobians[..., b]), axis=-1)


class GluedDofs:
    """G+Smo's DOF mapper of the multipatch: matching functions of the two sides of each
    interface share one global index; the functions on the Dirichlet (outer) sides come after the
    free ones (global index >= free)."""

    def __init__(self, mp, solution):
        conditions = gs.pde.gsBoundaryConditions()
        dirichlet = solution.expression()
        for side in mp.boundaries():
            conditions.addCondition(side, gs.pde.bctype.dirichlet, dirichlet, 0, False, 0)
        mapper = gs.assembler.createMapper(gs.core.gsMultiBasis(mp), mp, conditions, 1, 0, True, True)
        self.free = mapper.freeSize()
        self.size = mapper.size()
        self.of_patch = [np.array([mapper.index(i, p, 0) for i in range(mp.patch(p).basis().size())])
                         for p in range(mp.nPatches())]


class PatchMatrix:
    """The element matrices of one patch summed by (patch-local row, offset to the column): two
    given functions of a tensor-product element lie at the same index offset in every element,
    so a sum by bins replaces sorting every element entry."""

    def __init__(self, size):
        self.size, self.sums = size, None

    def add(self, local, matrices):
        if self.sums is None:
            self.offsets, code = np.unique(local[0][None, :] - local[0][:, None], return_inverse=True)
            self.code = code.reshape(local.shape[1], local.shape[1])
            self.sums = np.zeros(self.size * len(self.offsets))
        bins = local[:, :, None] * len(self.offsets) + self.code
        self.sums += np.bincount(bins.ravel(), matrices.ravel(), minlength=self.sums.size)

    def entries(self, of_patch):
        """(rows, columns, values) in global indices."""
        nonzero = np.flatnonzero(self.sums)
        rows, offset = np.divmod(nonzero, len(self.offsets))
        return of_patch[rows], of_patch[rows + self.offsets[offset]], self.sums[nonzero]


def sparse_matrix(parts, first, size):
    """The sum of the patches' (rows, columns, values) over global indices first..first + size - 1."""
    rows, cols, values = (np.concatenate(a) for a in zip(*parts))
    inside = (rows >= first) & (cols >= first)
    return scipy.sparse.csr_matrix((values[inside], (rows[inside] - first, cols[inside] - first)),
                                   shape=(size, size))


def jacobi_cg(matrix, rhs, what):
    """matrix x = rhs by conjugate gradients, diagonal preconditioner (both systems are SPD)."""
    inverse_diagonal = 1 / matrix.diagonal()
    preconditioner = scipy.sparse.linalg.LinearOperator(matrix.shape, lambda r: inverse_diagonal * r)
    x, info = scipy.sparse.linalg.cg(matrix, rhs, rtol=1e-12, M=preconditioner, maxiter=20000)
    if info != 0:
        raise AnalysisError("conjugate gradients did not converge on the %s" % what)
    return x


def boundary_values(mp, dofs, solution, points):
    """The Dirichlet DOFs: the L2 projection of u onto the spline space of all outer sides."""
    parts = []
    rhs = np.zeros(dofs.size)
    for ps in mp.boundaries():
        p, side = ps.patchIndex(), ps.side().index()
        mass = PatchMatrix(mp.patch(p).basis().size())
        for local, weights, values, _, x, jacobians in element_slabs(mp.patch(p), points, side):
            da = weights * side_measure(jacobians, side)
            mass.add(local, np.einsum("eq,eqf,eqg->efg", da, values, values, optimize=True))
            rhs += np.bincount(dofs.of_patch[p][local].ravel(),
                               np.einsum("eq,eqf->ef", da * solution.value(x), values).ravel(),
                               minlength=dofs.size)
        parts.append(mass.entries(dofs.of_patch[p]))
    # the free functions vanish on an outer side (clamped knots): their rows are zero, left out
    n = dofs.size - dofs.free
    return jacobi_cg(sparse_matrix(parts, dofs.free, n), rhs[dofs.free:], "boundary projection")


def stiffness_and_load(mp, dofs, solution, points):
    """The Galerkin system of -Δu = f over all global DOFs (free and Dirichlet)."""
    parts = []
    load = np.zeros(dofs.size)
    for p in range(mp.nPatches()):
        stiffness = PatchMatrix(mp.patch(p).basis().size())
        for local, weights, values, gradients, x, jacobians in element_slabs(mp.patch(p), points):
            det = np.linalg.det(jacobians)
            if not np.all(det > 0):
                raise AnalysisError("patch %d: det J <= 0 at a quadrature point (not valid solids)" % p)
            physical = gradients @ np.linalg.inv(jacobians)  # ∇x φ = J^-T ∇u φ, as rows
            scaled = physical * np.sqrt(weights * det)[..., None, None]
            E, Q, F, _ = scaled.shape
            flat = scaled.transpose(0, 2, 1, 3).reshape(E, F, Q * 3)
            stiffness.add(local, flat @ flat.transpose(0, 2, 1))
            load += np.bincount(dofs.of_patch[p][local].ravel(),
                                np.einsum("eq,eqf->ef", weights * det * solution.source(x), values).ravel(),
                                minlength=dofs.size)
        parts.append(stiffness.entries(dofs.of_patch[p]))
    return sparse_matrix(parts, 0, dofs.size), load


def relative_l2_error(mp, dofs, coefficients, solution, points):
    """‖u_h - u‖ / ‖u‖ over the solids, by Gauss quadrature on each element."""
    error = norm = 0.0
    for p in range(mp.nPatches()):
        for local, weights, values, _, x, jacobians in element_slabs(mp.patch(p), points):
            dx = weights * np.linalg.det(jacobians)
            u = solution.value(x)
            uh = np.einsum("eqf,ef->eq", values, coefficients[dofs.of_patch[p][local]])
            error += np.sum(dx * (uh - u) ** 2)
            norm += np.sum(dx * u ** 2)
    return math.sqrt(error / norm)


def solve_poisson(mp, solution):
    """The relative L2 error of the Galerkin solution on the multipatch as it is, and its free DOFs."""
    if any(min(mp.patch(p).basis().degree(d) for d in range(3)) < 1 for p in range(mp.nPatches())):
        raise AnalysisError("a patch of degree 0 has no H1 Galerkin solution")
    points = max(mp.patch(p).basis().degree(d) for p in range(mp.nPatches()) for d in range(3)) + 1
    with gismo_output_captured():
        try:
            dofs = GluedDofs(mp, solution)
        except RuntimeError as e:
            raise AnalysisError("G+Smo cannot glue the interfaces (%s)" % e)
    matrix, load = stiffness_and_load(mp, dofs, solution, points)
    coefficients = np.zeros(dofs.size)
    coefficients[dofs.free:] = boundary_values(mp, dofs, solution, points)
    free = slice(0, dofs.free)
    rhs = load[free] - matrix[free, dofs.free:] @ coefficients[dofs.free:]
    coefficients[free] = jacobi_cg(matrix[free, free], rhs, "Poisson system")
    # one point more per direction than the assembly: the error's quadrature is not the one
    # the Galerkin solution was computed with
    return relative_l2_error(mp, dofs, coefficients, solution, points + 1), dofs.free


def convergence(mp, refinements):
    """Per level 0..refinements of uniform refinement of `mp` (refined in place): the level, the
    free DOFs, the relative L2 error and its rate against the level before (None at level 0)."""
    solution = ManufacturedSolution(mp)
    previous = None
    for level in range(refinements + 1):
        if level:
            mp.uniformRefine()
        error, free = solve_poisson(mp, solution)
        yield level, free, error, math.log2(previous / error) if previous else None
        previous = error


def describe(path, mp):
    degrees = sorted({mp.patch(p).basis().degree(d) for p in range(mp.nPatches()) for d in range(3)})
    return ("%s: %d patches, %d glued interfaces, Dirichlet on %d outer sides, degree %s; "
            "-Δu = f, u = sin(πX) cos(πY) exp(Z) in the solids' box coordinates"
            % (path, mp.nPatches(), len(mp.interfaces()), len(mp.boundaries()),
               ",".join(map(str, degrees))))


class OneLineParser(argparse.ArgumentParser):
    def error(self, message):
        print("pillow: check --analysis: %s" % message, file=sys.stderr)
        sys.exit(2)


def main(argv):
    parser = OneLineParser(prog="pillow check SOLIDS.xml --analysis", description=__doc__.split("\n\n")[0])
    parser.add_argument("solids")
    parser.add_argument("--refinements", type=int, default=2, choices=range(6), metavar="N",
                        help="uniform refinements after the solids as they are, 0..5 (default 2)")
    args = parser.parse_args(argv)
    try:
        mp = read_solids(args.solids)
        print(describe(args.solids, mp), flush=True)
        print("%-11s %9s %20s %6s" % ("refinement", "dofs", "relative L2 error", "rate"))
        for level, free, error, rate in convergence(mp, args.refinements):
            print("%-11d %9d %20.3e %6s" % (level, free, error, "-" if rate is None else "%.2f" % rate),
                  flush=True)
    except AnalysisError as e:
        print("pillow: %s: %s" % (args.solids, e), file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
