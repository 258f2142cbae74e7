# VTK filter regression tests
