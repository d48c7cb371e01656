#!/usr/bin/python3
"""Check pillowref's pictures as an outside reader would (Python's XML parser).

  check_pictures.py demo2d DIR STEPS   every DIR/step-*.svg parses, holds one polygon per
                                       element (its data-elements, and steps.json's count),
                                       each pillow step adds the elements steps.json says,
                                       and there are exactly STEPS pictures
  check_pictures.py render SVG         the cut-away parses and holds one polygon per face
"""
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"


def polygons(path):
    root = ET.parse(path).getroot()
    if root.tag != NS + "svg":
        sys.exit(f"{path}: root element is {root.tag}, not svg")
    return root, len(root.findall(f".//{NS}polygon"))


def demo2d(folder, expected_steps):
    files = sorted(glob.glob(os.path.join(folder, "step-*.svg")))
    if len(files) != expected_steps:
        sys.exit(f"{folder}: {len(files)} step pictures, expected {expected_steps}")
    steps = json.load(open(os.path.join(folder, "steps.json")))["steps"]
    if [s["file"] for s in steps] != [os.path.basename(f) for f in files]:
        sys.exit("steps.json does not list the pictures in order")
    previous = None
    for f, s in zip(files, steps):
        root, n = polygons(f)
        if n != int(root.get("data-elements")) or n != s["elements"]:
            sys.exit(f"{f}: {n} polygons, data-elements {root.get('data-elements')}, steps.json {s['elements']}")
        if s["kind"] == "pillow" and n != previous + s["new_elements"]:
            sys.exit(f"{f}: {n} elements after the pillow, {previous} before plus {s['new_elements']} new")
        previous = n
    html = open(os.path.join(folder, "index.html")).read()
    for f in files:
        if os.path.basename(f) not in html:
            sys.exit(f"index.html does not list {f}")
    if "http://" in html.replace("http://www.w3.org", "") or "https://" in html:
        sys.exit("index.html refers to the network")
    print(f"{len(files)} pictures parse, one polygon per element, counts agree with steps.json")


def render(path):
    root, n = polygons(path)
    if n == 0 or n != int(root.get("data-faces")):
        sys.exit(f"{path}: {n} polygons, data-faces {root.get('data-faces')}")
    print(f"{path}: parses, {n} polygons = faces drawn")


if __name__ == "__main__":
    if sys.argv[1] == "demo2d":
        demo2d(sys.argv[2], int(sys.argv[3]))
    else:
        render(sys.argv[2])
