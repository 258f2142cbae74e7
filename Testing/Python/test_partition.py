"""PillowPartition through pvpython: cube parameterization and the 7 pillow blocks.

On a unit-cube tet mesh built here (the blocks are the pillowed cube itself: core volume 1/27,
each frustum 13/81) and on the shared hand and octopus tet meshes: 7 named blocks, volumes summing to
the input's, BlockCoords in [0, 1] with volume 1 per block, 18 block interfaces with no
triangle in three blocks, and the outputs writable as .vtm.
"""
import os

import numpy as np
import pytest
from paraview import servermanager as sm
from paraview import simple
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter

from pillow_test_meshes import kuhn_cube_grid

simple.LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())
NAMES = ["Core", "-X", "+X", "-Y", "+Y", "-Z", "+Z"]


def tet_volumes(points, cells):
    a, b, c, d = (points[cells[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


def tets_of(block):
    wrapped = dsa.WrapDataObject(block)
    return np.asarray(wrapped.Points), np.asarray(wrapped.Cells).reshape(-1, 5)[:, 1:]


def partition(source):
    """The filter proxy and its fetched output 0."""
    flt = globals()["PillowPartition"](Input=source)  # added by LoadPlugin
    flt.UpdatePipeline()
    return flt, sm.Fetch(flt)


def boundary_triangles(points, cells):
    """The faces used by one tet only, each as a sorted tuple of its points' coordinates."""
    faces = np.sort(np.concatenate([cells[:, [1, 2, 3]], cells[:, [0, 2, 3]],
                                    cells[:, [0, 1, 3]], cells[:, [0, 1, 2]]]), axis=1)
    unique, counts = np.unique(faces, axis=0, return_counts=True)
    return {tuple(sorted(tuple(points[v]) for v in f)) for f in unique[counts == 1]}


def check_blocks(blocks, input_volume, block_coords_in_cube=True):
    assert blocks.GetNumberOfBlocks() == 7
    total = 0.0
    volumes = []
    blocks_of_triangle = {}
    for b in range(7):
        assert blocks.GetMetaData(b).Get(blocks.NAME()) == NAMES[b]
        grid = blocks.GetBlock(b)
        points, cells = tets_of(grid)
        vol = tet_volumes(points, cells)
        assert (vol > 0).all()
        volumes.append(vol.sum())
        bc = dsa.WrapDataObject(grid).PointData["BlockCoords"]
        cube = dsa.WrapDataObject(grid).PointData["CubeCoords"]
        assert bc.shape == (grid.GetNumberOfPoints(), 3) and cube.shape == bc.shape
        if block_coords_in_cube:
            assert bc.min() >= 0.0 and bc.max() <= 1.0
        # The block's parameter cube is filled exactly once (signed volumes sum to 1).
        assert tet_volumes(np.asarray(bc), cells).sum() == pytest.approx(1.0, abs=1e-9)
        total += vol.sum()
        for tri in boundary_triangles(points, cells):
            blocks_of_triangle.setdefault(tri, []).append(b)
    assert total == pytest.approx(input_volume, rel=1e-9)
    # Conforming interfaces: a triangle is on the boundary of one block (the outer surface) or
    # two (an interface); the pillowed cube's 7 blocks meet in 18 pairs (6 core faces, 12
    # frustum edges).
    assert max(len(bs) for bs in blocks_of_triangle.values()) == 2
    assert len({tuple(bs) for bs in blocks_of_triangle.values() if len(bs) == 2}) == 18
    return volumes


def partition_shared_model(name, block_coords_in_cube=True):
    """Partitions a tet mesh of ../shared/data/models and checks its blocks."""
    path = os.path.join(os.environ["PILLOW_SHARED_DIR"], "data", "models", name)
    reader = simple.XMLUnstructuredGridReader(FileName=[path])
    reader.UpdatePipeline()
    points, cells = tets_of(sm.Fetch(reader))
    flt, blocks = partition(reader)
    check_blocks(blocks, tet_volumes(points, cells).sum(), block_coords_in_cube)
    return flt, blocks


def block_coords_folds(blocks):
    """Per block: the tets inverted in BlockCoords."""
    folds = []
    for b in range(blocks.GetNumberOfBlocks()):
        grid = blocks.GetBlock(b)
        _, cells = tets_of(grid)
        bc = np.asarray(dsa.WrapDataObject(grid).PointData["BlockCoords"])
        folds.append(int((tet_volumes(bc, cells) <= 0).sum()))
    return folds


def write_vtm(blocks, name):
    out = os.environ.get("PILLOW_TEST_OUT", "/tmp")
    os.makedirs(out, exist_ok=True)
    writer = vtkXMLMultiBlockDataWriter()
    writer.SetFileName(os.path.join(out, name))
    writer.SetInputData(blocks)
    assert writer.Write() == 1


def test_unit_cube_blocks_are_the_pillowed_cube():
    grid = kuhn_cube_grid(4)
    src = simple.TrivialProducer()
    src.GetClientSideObject().SetOutput(grid)
    _, blocks = partition(src)
    volumes = check_blocks(blocks, 1.0)
    assert volumes[0] == pytest.approx(1.0 / 27.0, abs=1e-12)
    for v in volumes[1:]:
        assert v == pytest.approx(13.0 / 81.0, abs=1e-12)
    # On the cube itself the cube parameterization is the identity.
    for b in range(7):
        g = dsa.WrapDataObject(blocks.GetBlock(b))
        assert np.abs(np.asarray(g.PointData["CubeCoords"]) - np.asarray(g.Points)).max() < 1e-9
    write_vtm(blocks, "partition_cube.vtm")


def test_octopus():
    # 452 vertices, one of them inside: the harmonic map crowds each long arm into a sliver
    # of its cube face, local untangling leaves 142 of the 4189 tets inverted; the global
    # untangling leaves 4, a refinement round and a second global run none: a bijection onto
    # the cube, cut into 7 conforming blocks.
    flt, blocks = partition_shared_model("octopus.vtu", block_coords_in_cube=False)
    field = blocks.GetFieldData()
    assert field.GetArray("InvertedHarmonic").GetValue(0) > 100
    # Arm cross-sections three vertices round lie in one patch: no cube map can keep them.
    assert field.GetArray("SplitInnerFaces").GetValue(0) > 0
    assert field.GetArray("GlobalUntangleRuns").GetValue(0) > 0
    assert field.GetArray("InvertedAfterUntangle").GetValue(0) == 0
    # RelocateCorners auto: with its corners relocated the partition fails (as in `pillow run`),
    # so they are kept as labelled.
    assert field.GetArray("CornersRelocated").GetValue(0) == 0
    # Output 2: the input's boundary with six patches, for editing the segmentation.
    patch_ids = np.asarray(dsa.WrapDataObject(sm.Fetch(flt, idx=2)).CellData["PatchId"])
    assert sorted(set(patch_ids.tolist())) == [0, 1, 2, 3, 4, 5]
    write_vtm(blocks, "partition_octopus.vtm")


def test_octopus_block_coords_unfolded():
    # The frustum block maps are not affine: 258 large, flat octopus tets of the cube map fold
    # in BlockCoords. Untangling repairs most; of the last five, four need a vertex slid along
    # an edge three blocks share and one, a needle across the arm, its longest inner edge split
    # (so a block has more tets than the cube map's share, conforming still: check_blocks).
    _, blocks = partition_shared_model("octopus.vtu", block_coords_in_cube=False)
    assert block_coords_folds(blocks) == [0] * 7
    assert blocks.GetFieldData().GetArray("FoldedBlockTets").GetValue(0) == 0


def test_hand():
    # A real tet mesh with thin fingers: the harmonic map folds tets along concave patch
    # curves; sliding boundary vertices and refining the tets left inverted repairs them all.
    _, blocks = partition_shared_model("hand.vtu")
    field = blocks.GetFieldData()
    assert field.GetArray("InvertedAfterUntangle").GetValue(0) == 0
    assert field.GetArray("InvertedHarmonic").GetValue(0) > 0  # there was something to repair
    assert field.GetArray("CornersRelocated").GetValue(0) == 1  # auto: relocated, as run
    # 80 tets thin in the cube fold under the frustum maps; unfoldBlockCoords repairs them all
    # (slides the vertices of the interfaces in both blocks glued into one chart).
    assert block_coords_folds(blocks) == [0] * 7
    assert field.GetArray("FoldedBlockTets").GetValue(0) == 0


def bent_capsule(x, y, z):
    """Distance to a 120° arc of radius 1.5 in the xy plane, minus the tube radius 0.45."""
    angle = np.clip(np.arctan2(y, x), -np.pi / 3, np.pi / 3)
    return np.sqrt((x - 1.5 * np.cos(angle)) ** 2 + (y - 1.5 * np.sin(angle)) ** 2 + z ** 2) - 0.45


def test_bent_capsule_untangled_persistently():
    # A solid never tuned on, 8.4k surface vertices, its corners relocated (run's first try):
    # the harmonic map inverts 190 tets and untangling with refinement leaves 6, then 5, and
    # 40 (feeding on itself); untangled again keeping each run's fewest inverted and refining
    # on through a round that leaves a few more (4, 5, 0), none. (As labelled, 8 stay.) The
    # stretch-minimized boundary map (StretchRounds, default 10) fails first, plainly and
    # persistently; the fourth try, the mean-value map untangled persistently, is kept.
    from pillow_test_meshes import implicit_surface
    out = os.environ.get("PILLOW_TEST_OUT", "/tmp")
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "bent_capsule.stl")
    assert implicit_surface(bent_capsule, (0.0, 2.1, -1.9, 1.9, -0.6, 0.6), 48, path) > 8000
    # The surface as marching cubes gives it (relaxed, its harmonic map inverts far fewer).
    mesh = TetGenMesh(Input=simple.OpenDataFile(path), SurfaceRelaxation=0)  # noqa: F821 (added by LoadPlugin)
    mesh.UpdatePipeline()
    points, cells = tets_of(sm.Fetch(mesh))
    flt = PillowPartition(Input=mesh, RelocateCorners=1)  # noqa: F821
    flt.UpdatePipeline()
    blocks = sm.Fetch(flt)
    check_blocks(blocks, tet_volumes(points, cells).sum(), block_coords_in_cube=False)
    field = blocks.GetFieldData()
    assert field.GetArray("InvertedHarmonic").GetValue(0) > 100
    assert field.GetArray("PersistentUntangle").GetValue(0) == 1
    assert field.GetArray("MeanValueFallback").GetValue(0) == 1
    assert field.GetArray("FaceStretch").GetValue(0) == field.GetArray("FaceStretchMeanValue").GetValue(0)
    assert field.GetArray("InvertedAfterUntangle").GetValue(0) == 0
    assert block_coords_folds(blocks) == [0] * 7


def test_needle_rich_dumbbell_partitions_once_relaxed():
    # A marching-cubes dumbbell of 31.8k surface vertices (3% of its triangles needles): as
    # given, 107 tets stay inverted in the cube map after 7 minutes of untangling (43 with its
    # corners relocated); relaxed tangentially by TetGenMesh's default, it partitions in
    # seconds, every BlockCoords tet positive.
    from pillow_test_meshes import dumbbell, implicit_surface
    out = os.environ.get("PILLOW_TEST_OUT", "/tmp")
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "dumbbell_31k.stl")
    assert implicit_surface(dumbbell, (-1.9, 1.9, -0.9, 0.9, -0.9, 0.9), 93, path) == 31774
    mesh = TetGenMesh(Input=simple.OpenDataFile(path))  # noqa: F821 (added by LoadPlugin)
    mesh.UpdatePipeline()
    tets = sm.Fetch(mesh)
    notes = tets.GetFieldData().GetAbstractArray("InputNotes")
    assert any(notes.GetValue(i).startswith("relaxed ") for i in range(notes.GetNumberOfValues()))
    points, cells = tets_of(tets)
    flt, blocks = partition(mesh)
    check_blocks(blocks, tet_volumes(points, cells).sum(), block_coords_in_cube=False)
    field = blocks.GetFieldData()
    assert field.GetArray("InvertedAfterUntangle").GetValue(0) == 0
    assert field.GetArray("PersistentUntangle").GetValue(0) == 0
    assert block_coords_folds(blocks) == [0] * 7


def partition_penguin(with_curves=False, **props):
    """The penguin's TetGen mesh partitioned as run does (corners relocated), blocks checked:
    its field data."""
    path = os.path.join(os.environ["PILLOW_SHARED_DIR"], "data", "models", "penguin.obj")
    mesh = TetGenMesh(Input=simple.OpenDataFile(path))  # noqa: F821 (added by LoadPlugin)
    mesh.UpdatePipeline()
    points, cells = tets_of(sm.Fetch(mesh))
    part = PillowPartition(Input=mesh, RelocateCorners=1, **props)  # noqa: F821
    (CurveFit(Input=part, Degree=3) if with_curves else part).UpdatePipeline()  # noqa: F821
    blocks = sm.Fetch(part)
    check_blocks(blocks, tet_volumes(points, cells).sum())
    assert block_coords_folds(blocks) == [0] * 7
    return blocks


def head_shares(blocks):
    """The penguin's head (y > 0.5): its share of the physical volume and of the cube's."""
    physical = parameter = total = 0.0
    for b in range(7):
        grid = blocks.GetBlock(b)
        points, cells = tets_of(grid)
        cube = np.asarray(dsa.WrapDataObject(grid).PointData["CubeCoords"])
        vol, cube_vol = tet_volumes(points, cells), tet_volumes(cube, cells)
        head = points[cells].mean(axis=1)[:, 1] > 0.5
        physical, parameter, total = physical + vol[head].sum(), parameter + cube_vol[head].sum(), total + vol.sum()
    return physical / total, parameter


def test_corner_relocation_keeps_the_partition_sound():
    # The penguin's labelled corners include two close together (a curve 0.03 of the mean of
    # its parallel curves; without the det J untangling of CurveFit no valid solid starts
    # there). Relocated: seven sound blocks, and the curves stage starts and fits. (The
    # normal labelling's segmentation, ChooseSegmentation off: the next test's first.)
    blocks = partition_penguin(with_curves=True, ChooseSegmentation=0)
    field = blocks.GetFieldData()
    assert field.GetAbstractArray("SegmentationMethod").GetValue(0) == "normals"
    assert field.GetArray("SegmentationCandidates").GetValue(0) == 1
    assert field.GetArray("CrushedShare").GetValue(0) == field.GetArray("CrushedShareFirst").GetValue(0)
    # Its head, with the back in one patch, is a bulb on a neck: the harmonic map leaves it
    # under a tenth of its share of the cube (the solids then miss it: volume error 16%).
    physical, parameter = head_shares(blocks)
    assert physical == pytest.approx(0.117, abs=0.002)
    assert parameter < physical / 5


def test_segmentation_choice_gives_the_penguins_head_its_share():
    # As run partitions it (corners relocated, ChooseSegmentation on by default): the normal
    # labelling's harmonic map crushes 17% of the volume (tets under 1/1000 of their share);
    # of the 9 segmentations the automatic construction can make, the fourth (cut graph, the
    # height as polar axis, small caps) crushes 8%, and the head gets more than its share.
    blocks = partition_penguin()
    field = blocks.GetFieldData()
    assert field.GetAbstractArray("SegmentationMethod").GetValue(0) == "cut-graph"
    assert field.GetArray("SegmentationCandidates").GetValue(0) == 9
    assert field.GetArray("SegmentationCandidate").GetValue(0) == 3
    first, kept = field.GetArray("CrushedShareFirst").GetValue(0), field.GetArray("CrushedShare").GetValue(0)
    assert first == pytest.approx(0.174, abs=0.003)
    assert kept == pytest.approx(0.079, abs=0.003)
    assert field.GetArray("InvertedAfterUntangle").GetValue(0) == 0
    physical, parameter = head_shares(blocks)
    assert parameter > physical


def test_bad_input_gives_empty_output():
    grid = vtkUnstructuredGrid()
    src = simple.TrivialProducer()
    src.GetClientSideObject().SetOutput(grid)
    _, blocks = partition(src)
    assert blocks.GetNumberOfBlocks() == 0
