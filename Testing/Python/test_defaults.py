"""Every default has one home, Core's options structs (PartitionOptions, PillowFitOptions,
QualityOptions, SurfaceRepairOptions, TetGenOptions, ...): the filters' constructors take
theirs from them. This checks the copies that cannot read them: each proxy's XML default_values
against its filter as constructed (a fresh proxy's VTK object, before any property is pushed,
read through its PrintSelf), and each of run's argparse defaults against the properties run
sets from it (pillow_pipeline.OPTION_PROPERTIES, which run builds its filters from).
"""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

import pytest
from paraview import servermanager as sm
from paraview.simple import LoadPlugin

sys.path.insert(0, os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Tools"))
import pillow_pipeline as pp  # noqa: E402

LoadPlugin(os.environ["PILLOW_PLUGIN"], remote=False, ns=globals())

# run's options that are no filter property.
NOT_PROPERTIES = {"mesh", "out", "method", "until", "weights", "patches", "layout", "quiet"}


def declared():
    """(group, name) of every proxy with a VTK class in the plugin's XML files."""
    out = []
    for path in sorted(glob.glob(os.path.join(os.environ["PILLOW_SOURCE_DIR"], "Plugin", "*.xml"))):
        for group in ET.parse(path).getroot().iter("ProxyGroup"):
            out += [(group.get("name"), p.get("name")) for p in group if p.get("class")]
    return out


PROXIES = declared()


def fresh(group, name):
    """A new proxy: its properties hold the XML defaults, its VTK object its constructor's
    values (nothing is pushed before UpdateVTKObjects)."""
    proxy = sm.ProxyManager().SMProxyManager.NewProxy(group, name)
    assert proxy is not None, (group, name)
    return proxy


def printed(vtk_object):
    """The "Name: value" lines of a VTK object's PrintSelf, at its own indent."""
    values = {}
    for line in str(vtk_object).splitlines():
        m = re.match(r"^  (\w+): (.*)$", line)
        if m and m.group(1) not in values:
            values[m.group(1)] = m.group(2)
    return values


def numbers(text):
    """"0,0,0,0" -> [0, 0, 0, 0]; "1 (certified)" -> [1]; "0.005" -> [0.005]."""
    return [float(part.split()[0]) for part in text.split(",")]


def xml_default(prop):
    return [prop.GetElement(i) for i in range(prop.GetNumberOfElements())]


def properties(proxy):
    """The vector properties a user sets (no inputs, no information-only ones)."""
    it = proxy.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        prop = it.GetProperty()
        if prop.IsA("vtkSMVectorProperty") and not prop.IsA("vtkSMInputProperty") \
                and not prop.GetInformationOnly():
            yield it.GetKey(), prop
        it.Next()


@pytest.mark.parametrize("group,name", PROXIES)
def test_xml_defaults_are_the_filters(group, name):
    proxy = fresh(group, name)
    checked = 0
    for key, prop in properties(proxy):
        if prop.IsA("vtkSMStringVectorProperty") and not prop.GetDefaultValue(0):
            continue  # FileName: no default
        owner = prop.GetParent()  # a subproxy's VTK object for an exposed property
        command = prop.GetCommand()
        assert command and command.startswith("Set"), (name, key)
        values = printed(owner.GetClientSideObject())
        field = command[3:]
        assert field in values, "%s.%s: its filter's PrintSelf does not print %s" % (name, key, field)
        assert numbers(values[field]) == pytest.approx(xml_default(prop), rel=1e-12), \
            "%s.%s: XML default %s, the filter's %s" % (name, key, xml_default(prop), values[field])
        checked += 1
    assert checked > 0 or name == "BSplineSolidsReader"


def run_defaults():
    return {a.dest: a.default for a in pp.run_parser()._actions if a.dest != "help"}


def test_every_run_option_sets_properties_by_the_table():
    mapped = {dest for dest, _, _, _ in pp.OPTION_PROPERTIES}
    assert set(run_defaults()) - NOT_PROPERTIES == mapped
    # Each choice maps onto a property value.
    for action in pp.run_parser()._actions:
        for dest, _, prop, value in pp.OPTION_PROPERTIES:
            if dest == action.dest and action.choices:
                assert all(value(c) is not None for c in action.choices), (dest, prop)


@pytest.mark.parametrize("dest,proxy,prop", [(d, p, name) for d, proxies, name, _ in pp.OPTION_PROPERTIES
                                             for p in proxies])
def test_run_defaults_are_the_filters(dest, proxy, prop):
    value = dict((d, v) for d, _, _, v in pp.OPTION_PROPERTIES)[dest]
    expected = value(run_defaults()[dest])
    xml = xml_default(fresh("filters", proxy).GetProperty(prop))
    assert [float(v) for v in (expected if isinstance(expected, list) else [expected])] == pytest.approx(xml), \
        "run --%s: %s, %s.%s: %s" % (dest.replace("_", "-"), expected, proxy, prop, xml)


def test_partition_defaults_differ_from_the_segmentations_on_purpose():
    # SegmentationOptions::relocateCorners is off; the recipe's PartitionOptions, the product's
    # default, relocates them (Auto): PillowPartition, PillowStart and run agree on that.
    for name in ("PillowPartition", "PillowStart"):
        assert xml_default(fresh("filters", name).GetProperty("RelocateCorners")) == [2]
    assert run_defaults()["relocate_corners"] == "auto"
