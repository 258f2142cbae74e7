"""ParaView chooses our reader for G+Smo files with no question: OpenDataFile on a solids.xml
gives the G+Smo reader's proxy and the solids, while other .xml files are not claimed by it
(a CityGML file still opens with the CityGML reader).

ParaView 5.11 offers a file to the readers of its extension in the order of their proxy names
and takes the first whose CanReadFile says yes; its CityGML reader claims every .xml
(Plugin/GismoReader.xml says how ours comes first).
"""
import os

from paraview import servermanager as sm
from paraview.simple import Delete, LoadPlugin, OpenDataFile

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())

SRC = os.environ["PILLOW_SOURCE_DIR"]
OUT = os.path.join(os.environ["PILLOW_TEST_OUT"], "reader_choice")
os.makedirs(OUT, exist_ok=True)
OURS = "BSplineSolidsReader"

# One building of one square face at LOD 1 (CityGML 2.0; the prefixes are those VTK's reader
# looks for).
CITYGML = """<?xml version="1.0" encoding="UTF-8"?>
<core:CityModel xmlns:core="http://www.opengis.net/citygml/2.0"
    xmlns:bldg="http://www.opengis.net/citygml/building/2.0" xmlns:gml="http://www.opengis.net/gml">
  <core:cityObjectMember>
    <bldg:Building gml:id="b1">
      <bldg:lod1MultiSurface><gml:MultiSurface><gml:surfaceMember><gml:Polygon>
        <gml:exterior><gml:LinearRing>
          <gml:posList>0 0 0 1 0 0 1 1 0 0 1 0 0 0 0</gml:posList>
        </gml:LinearRing></gml:exterior>
      </gml:Polygon></gml:surfaceMember></gml:MultiSurface></bldg:lod1MultiSurface>
    </bldg:Building>
  </core:cityObjectMember>
</core:CityModel>
"""


def written(name, text):
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def claimed_by(path):
    factory = sm.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    found = factory.GetReaders(path, sm.ActiveConnection.Session)  # (group, name, label) triples
    return [found.GetString(i) for i in range(1, found.GetLength(), 3)]


def test_open_data_file_reads_gismo_solids_with_our_reader():
    for path, patches, cells in [(os.path.join(SRC, "Data", "sample_solids.xml"), 7, 125),
                                 (os.path.join(SRC, "Testing", "Data", "pillowed_lshape.xml"), 17, 1)]:
        reader = OpenDataFile(path)
        assert reader.GetXMLName() == OURS, (path, reader.GetXMLName())
        solids = sm.Fetch(reader)
        assert solids.GetNumberOfBlocks() == patches
        # the control nets: (n - 1)^3 cells for n control points per direction
        assert all(solids.GetBlock(i).GetNumberOfCells() == cells for i in range(patches))
        Delete(reader)


def test_other_xml_files_are_not_claimed_by_our_reader():
    city = written("building.gml.xml", CITYGML)
    assert OURS not in claimed_by(city)
    reader = OpenDataFile(city)
    assert reader.GetXMLName() == "CityGML Reader"
    reader.LOD = 1
    assert sm.Fetch(reader).GetNumberOfCells() > 0
    Delete(reader)
    for name, text in [
        ("bivariate.xml", '<xml>\n <Geometry type="TensorBSpline2" id="0"/>\n</xml>\n'),
        ("other_root.xml", '<?xml version="1.0"?>\n<doc><Geometry type="TensorBSpline3"/></doc>\n'),
        ("in_a_comment.xml", '<!-- <xml> <Geometry type="TensorBSpline3"> -->\n<doc/>\n'),
    ]:
        assert OURS not in claimed_by(written(name, text)), name


def test_our_reader_claims_gismo_files_after_a_declaration_and_comments():
    path = written("commented.xml", '<?xml version="1.0"?>\n<!-- solids -->\n<xml>\n'
                   ' <Geometry id="0" type="TensorBSpline3">\n')
    assert OURS in claimed_by(path)
