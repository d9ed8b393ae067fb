"""The URDFs shipped in python/fuzzyarm/data/robots are example-robot-data's, stripped to what
the dynamics read: this is the function that strips them (tests/test_model_from_urdf.py checks
that the shipped files are its output for the installed example-robot-data).

    python tests/urdf_strip.py   # writes them again from the installed example-robot-data
"""

from __future__ import annotations

import importlib.metadata
from pathlib import Path

from lxml import etree

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "python" / "fuzzyarm" / "data" / "robots"
# name -> (path inside example-robot-data's robots folder, upstream, licence)
ROBOTS = {
    "ur5": (
        "ur_description/urdf/ur5_robot.urdf",
        "https://github.com/ros-industrial/universal_robot (ur_description)",
        "BSD",
    ),
    "panda": (
        "panda_description/urdf/panda.urdf",
        "https://github.com/frankaemika/franka_ros (franka_description)",
        "Apache-2.0",
    ),
}
KEEP = {
    "robot",
    "link",
    "joint",
    "inertial",
    "origin",
    "mass",
    "inertia",
    "parent",
    "child",
    "axis",
    "limit",
    "dynamics",
    "mimic",
}


def example_robot_data(relative: str) -> Path | None:
    """A file of the installed example-robot-data package, or None if it is not installed."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    path = Path(str(dist.locate_file(f"cmeel.prefix/share/example-robot-data/robots/{relative}")))
    return path if path.is_file() else None


def strip(text: bytes, name: str) -> str:
    """Only the elements of KEEP (no meshes, transmissions, Gazebo or comments), with a header."""
    relative, upstream, licence = ROBOTS[name]
    root = etree.fromstring(text, etree.XMLParser(remove_blank_text=True, remove_comments=True))
    for element in list(root.iter()):
        if not isinstance(element.tag, str) or etree.QName(element).localname not in KEEP:
            element.getparent().remove(element)
    for element in root.iter():
        element.tail = None
        if len(element):
            element.text = None
    etree.indent(root, space="  ")
    dist = importlib.metadata.version("example-robot-data")
    header = (
        f"<!-- From example-robot-data {dist}, robots/{relative}; upstream {upstream}, licence {licence}.\n"
        "     Stripped by tests/urdf_strip.py to the links, joints and inertias (no meshes). -->\n"
    )
    return '<?xml version="1.0"?>\n' + header + etree.tostring(root, encoding="unicode") + "\n"


if __name__ == "__main__":
    for robot, (rel, _, _) in ROBOTS.items():
        source = example_robot_data(rel)
        if source is None:
            raise SystemExit("example-robot-data is not installed")
        (SHIPPED / f"{robot}.urdf").write_text(strip(source.read_bytes(), robot))
        print("wrote", SHIPPED / f"{robot}.urdf")
