"""Plain python3 test of the plugin's server-manager XML (no ParaView needed).

    python3 TestFisheyeXMLDocumentation.py Plugin/FisheyeLens.xml

Fails when
- the proxy or any property that is not information_only lacks a non-empty <Documentation>;
- the pvpython names (ParaView makes them from the XML label, keeping letters, digits and '_')
  are not exactly the ones issues 2 and 11 ask for, or two properties get the same name;
- the enumerations and defaults differ from the documented ones
  (SliceOrientation XY|YZ|XZ = XY, Interpolation Nearest|Linear|Cubic = Linear,
  OutputMode Slice|Volume|Slice in Volume = Slice, LensEnabled boolean = 1,
  Profile Thesis TPS|Linear|Gaussian|Sarkar-Brown = Thesis TPS, Magnification 2 in [1, 16],
  SourceCoordinates boolean = 0);
- SliceIndex, Center, Radius or InnerRadius do not take their defaults from the input
  (a range domain fed by an information_only property).
"""

import string
import sys
import xml.etree.ElementTree as ET

PROPERTY_TAGS = {"IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty",
                 "IdTypeVectorProperty", "InputProperty", "ProxyProperty"}
EXPECTED_NAMES = {"Input", "SliceOrientation", "SliceIndex", "Center", "Radius", "InnerRadius",
                  "Interpolation", "OutputMode", "LensEnabled", "NumberOfThreads", "Profile",
                  "Magnification", "SourceCoordinates", "ProbePoint"}
EXPECTED_ENUMS = {
    "SliceOrientation": ([("0", "XY"), ("1", "YZ"), ("2", "XZ")], "0"),
    "Interpolation": ([("0", "Nearest"), ("1", "Linear"), ("2", "Cubic")], "1"),
    "OutputMode": ([("0", "Slice"), ("1", "Volume"), ("2", "Slice in Volume")], "0"),
    "Profile": ([("0", "Thesis TPS"), ("1", "Linear"), ("2", "Gaussian"), ("3", "Sarkar-Brown")],
                "0"),
}
INPUT_DERIVED = {"SliceIndex": "IntRangeDomain", "Center": "DoubleRangeDomain",
                 "Radius": "DoubleRangeDomain", "InnerRadius": "DoubleRangeDomain"}

failures = []


def check(condition, message):
    print(("ok:   " if condition else "FAIL: ") + message)
    if not condition:
        failures.append(message)


def pvpython_name(element):
    """paraview.servermanager's rule: the label (or the name) with only [A-Za-z0-9_] kept."""
    label = element.get("label") or element.get("name")
    valid = "_" + string.ascii_letters + string.digits
    name = "".join(c for c in label if c in valid)
    return name if name and name[0].isalpha() else "a" + name


def documentation_text(element):
    doc = element.find("Documentation")
    if doc is None:
        return ""
    return " ".join("".join(doc.itertext()).split())


xml_path = sys.argv[1]
root = ET.parse(xml_path).getroot()
# FisheyeSliceFilter's element names its server-manager class (vtkSMFisheyeSliceFilterProxy).
proxies = root.findall(".//SourceProxy") + root.findall(".//FisheyeSliceFilterProxy")
check(len(proxies) >= 1, "%s defines %d source proxies" % (xml_path, len(proxies)))
lens = [p for p in proxies if p.get("name") == "FisheyeSliceFilter"]
check(len(lens) == 1, "exactly one proxy named FisheyeSliceFilter")

for proxy in proxies:
    pname = proxy.get("name")
    check(len(documentation_text(proxy)) > 0, "proxy %s has a non-empty Documentation" % pname)
    names = {}
    for prop in proxy:
        if prop.tag not in PROPERTY_TAGS:
            continue
        if prop.get("information_only") == "1":
            continue
        name = pvpython_name(prop)
        check(len(documentation_text(prop)) > 0,
              "%s.%s (pvpython %s) has a non-empty Documentation" % (pname, prop.get("name"), name))
        check(name not in names, "%s: pvpython name %s is unique" % (pname, name))
        names[name] = prop

    if pname != "FisheyeSliceFilter":
        continue
    check(set(names) == EXPECTED_NAMES,
          "pvpython names %s == %s" % (sorted(names), sorted(EXPECTED_NAMES)))
    for name, (entries, default) in EXPECTED_ENUMS.items():
        prop = names.get(name)
        if prop is None:
            check(False, "%s exists" % name)
            continue
        found = [(e.get("value"), e.get("text")) for e in prop.findall("EnumerationDomain/Entry")]
        check(found == entries, "%s entries %s == %s" % (name, found, entries))
        check(prop.get("default_values") == default,
              "%s default %s == %s" % (name, prop.get("default_values"), default))
    enabled = names.get("LensEnabled")
    check(enabled is not None and enabled.find("BooleanDomain") is not None
          and enabled.get("default_values") == "1", "LensEnabled is a boolean, default 1")
    coordinates = names.get("SourceCoordinates")
    check(coordinates is not None and coordinates.find("BooleanDomain") is not None
          and coordinates.get("default_values") == "0", "SourceCoordinates is a boolean, default 0")
    magnification = names.get("Magnification")
    domain = magnification.find("DoubleRangeDomain") if magnification is not None else None
    check(magnification is not None and magnification.get("default_values") == "2"
          and domain is not None and domain.get("min") == "1" and domain.get("max") == "16",
          "Magnification default 2, range [1, 16]")
    threads = names.get("NumberOfThreads")
    check(threads is not None and threads.get("default_values") == "0",
          "NumberOfThreads default 0 (all cores)")
    info_names = {p.get("name") for p in proxy if p.get("information_only") == "1"}
    for name, domain_tag in INPUT_DERIVED.items():
        prop = names.get(name)
        domain = prop.find(domain_tag) if prop is not None else None
        required = domain.findall("RequiredProperties/Property") if domain is not None else []
        ok = domain is not None and domain.get("default_mode") in ("min", "mid", "max") and \
            any(r.get("name") in info_names for r in required)
        check(ok, "%s takes its default from the input (%s with default_mode and an "
                  "information_only RequiredProperty)" % (name, domain_tag))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
