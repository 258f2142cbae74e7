"""An analysis runs on our solids: the Poisson problem with a manufactured solution of
Tools/pillow_poisson.py (the code of `pillow check SOLIDS.xml --analysis`), solved with G+Smo's
Python bindings on the multipatch, Dirichlet data on the outer sides, the interfaces glued, at
uniform refinements. The relative L2 error must fall at a rate of at least 3.5 over the last
refinement (degree 3: the optimal rate is p + 1 = 4).

Cases: the bundled sample solids (7 cubic blocks) and the pillowed L-shaped polycube (17 blocks,
44 interfaces), committed trilinear and elevated to degree 3 here (the same geometry exactly);
its patches are single elements, so it takes one refinement more to reach the asymptotic rate.
Measured errors and rates: Testing/MEASUREMENTS.md#iga-analysis.

Run by ctest (label iga) with the python of the venv `./pillow test` makes under the build folder.
Usage: poisson_convergence.py SOURCE_DIR
"""
import os
import sys

MIN_RATE = 3.5

# file, degree elevation to cubic, uniform refinements
CASES = [
    ("Data/sample_solids.xml", 0, 2),
    ("Testing/Data/pillowed_lshape.xml", 2, 3),
]


def main(source):
    sys.path.insert(0, os.path.join(source, "Tools"))
    import pillow_poisson

    for path, elevation, refinements in CASES:
        mp = pillow_poisson.read_solids(os.path.join(source, path))
        if elevation:
            mp.degreeElevate(elevation)
        rows = list(pillow_poisson.convergence(mp, refinements))
        for level, dofs, error, rate in rows:
            print("%s: refinement %d, %d dofs, relative L2 error %.3e, rate %s"
                  % (path, level, dofs, error, "-" if rate is None else "%.2f" % rate), flush=True)
        errors = [row[2] for row in rows]
        assert all(a > b for a, b in zip(errors, errors[1:])), (path, "the error does not fall", errors)
        assert rows[-1][3] >= MIN_RATE, (path, "rate over the last refinement", rows[-1][3])
    print("Poisson convergence ok")


if __name__ == "__main__":
    main(sys.argv[1])
