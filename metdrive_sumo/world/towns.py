"""The SUMO towns: registry, netconvert build with a content-hashed cache, net resolution and stats.

Town sources are plain SUMO XML in ``networks/`` (written by ``networks/generate.py``). Built nets go
to ``networks/.cache/<town>-<hash>.net.xml``; the hash covers the input files' contents and the
netconvert options, so a town is rebuilt only when its sources (or the options) change.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import sumolib

from metdrive_sumo.errors import UserError

TOWNS: tuple[str, ...] = ("town01", "town02", "town03", "town04", "town05", "town06", "town07", "town10")
NETWORKS_DIR = Path(__file__).resolve().parents[2] / "networks"

# netconvert options of every build (inputs and output are added per run). The towns' sidewalks are
# explicit in roads.typ.xml; lights give one approach green at a time with CARLA's timing (10 s green,
# 3 s yellow, 2 s all red): a light stays red at most 47 s at a cross junction, under the 55 s after
# which TransFuser's creep rule drives on (control.pid). With 20 s greens it stayed red 69 s.
TOWN_OPTIONS: tuple[str, ...] = (
    "--no-turnarounds", "true",
    "--junctions.corner-detail", "5",
    "--default.junctions.radius", "8",
    "--crossings.guess", "true",
    "--tls.default-type", "static",
    "--tls.layout", "incoming",
    "--tls.green.time", "10",
    "--tls.allred.time", "2",
    "--no-warnings", "true",
)
OPENDRIVE_OPTIONS: tuple[str, ...] = (
    "--opendrive.import-all-lanes", "true",
    "--sidewalks.guess", "true",
    "--sidewalks.guess.max-speed", "13.89",
    *TOWN_OPTIONS,
)
# SUMO's type maps (in data/typemap) that import OpenDRIVE driving lanes and sidewalks as such.
OPENDRIVE_TYPEMAPS: tuple[str, ...] = ("opendriveNetconvert.typ.xml", "opendriveNetconvertPedestrians.typ.xml")

Inputs = list[tuple[str, Path]]  # (netconvert option, input file), in a fixed order


class NetError(UserError):
    """A net that cannot be found, built or read; the message is one line."""


@dataclass(frozen=True)
class TownInfo:
    """Static statistics of a net. `junctions` counts nodes where three or more roads meet;
    `lane_km` and `max_driving_lanes` count lanes open to passenger cars on normal edges."""

    name: str
    size_x_m: float
    size_y_m: float
    junctions: int
    traffic_lights: int
    crossings: int
    lane_km: float
    max_driving_lanes: int


def town_sources(name: str, networks_dir: Path = NETWORKS_DIR) -> Inputs:
    """The netconvert inputs of a town."""
    if name not in TOWNS:
        raise NetError(f"unknown town {name!r} (known: {', '.join(TOWNS)})")
    sources = [("--type-files", networks_dir / "roads.typ.xml"),
               ("--node-files", networks_dir / f"{name}.nod.xml"),
               ("--edge-files", networks_dir / f"{name}.edg.xml")]
    for _, path in sources:
        if not path.is_file():
            raise NetError(f"town source missing: {path}")
    return sources


def build_town(name: str, networks_dir: Path = NETWORKS_DIR) -> Path:
    """The built net of a town, running netconvert only if its sources or options changed."""
    return _cached_netconvert(town_sources(name, networks_dir), TOWN_OPTIONS, networks_dir / ".cache", name, name)


def resolve_net(spec: str | Path, networks_dir: Path = NETWORKS_DIR) -> Path:
    """A town name -> its built net; a ``.net.xml`` path -> itself (checked to parse); an ``.xodr``
    path -> a net converted from it (cached). Anything else raises NetError."""
    text = str(spec)
    if text.lower() in TOWNS:
        return build_town(text.lower(), networks_dir)
    path = Path(text)
    if path.name.endswith(".net.xml"):
        _read_net(_existing(path))
        return path.resolve()
    if path.suffix == ".xodr":
        typemaps = sumo_home() / "data" / "typemap"
        inputs = [("--opendrive-files", _existing(path)), *(("--type-files", typemaps / t) for t in OPENDRIVE_TYPEMAPS)]
        return _cached_netconvert(inputs, OPENDRIVE_OPTIONS, networks_dir / ".cache", f"xodr-{path.stem}", text)
    if path.suffix or len(path.parts) > 1:
        raise NetError(f"unsupported net {text!r}: expected a town name, a .net.xml or an .xodr file")
    raise NetError(f"unknown town {text!r} (known: {', '.join(TOWNS)})")


def town_info(name_or_path: str | Path) -> TownInfo:
    """Size, junction, light, crossing and lane statistics of a town or net file."""
    net = _read_net(resolve_net(name_or_path), withInternal=True)
    x0, y0, x1, y1 = net.getBoundary()
    driving = [[lane for lane in e.getLanes() if lane.allows("passenger")]
               for e in net.getEdges() if e.getFunction() == ""]
    text = str(name_or_path)
    return TownInfo(
        name=text.lower() if text.lower() in TOWNS else Path(text).name.removesuffix(".net.xml").removesuffix(".xodr"),
        size_x_m=round(x1 - x0, 1),
        size_y_m=round(y1 - y0, 1),
        junctions=sum(1 for n in net.getNodes() if len(n.getNeighboringNodes()) >= 3),
        traffic_lights=len(net.getTrafficLights()),
        crossings=sum(1 for e in net.getEdges() if e.getFunction() == "crossing"),
        lane_km=round(sum(lane.getLength() for lanes in driving for lane in lanes) / 1000.0, 2),
        max_driving_lanes=max((len(lanes) for lanes in driving), default=0),
    )


def sumo_home() -> Path:
    """SUMO's installation folder: the eclipse-sumo package's, else $SUMO_HOME."""
    try:
        import sumo
    except ImportError as error:
        if "SUMO_HOME" not in os.environ:
            raise NetError("SUMO not found: install eclipse-sumo or set SUMO_HOME") from error
        return Path(os.environ["SUMO_HOME"])
    return Path(sumo.SUMO_HOME)


def netconvert_binary() -> Path:
    """netconvert in SUMO's installation folder, else the one on PATH."""
    packaged = sumo_home() / "bin" / "netconvert"
    if packaged.is_file():
        return packaged
    found = shutil.which("netconvert")
    if found is None:
        raise NetError(f"netconvert not found in {packaged.parent} or on PATH")
    return Path(found)


def _cached_netconvert(inputs: Inputs, options: tuple[str, ...], cache_dir: Path, stem: str, subject: str) -> Path:
    """Run netconvert into cache_dir/<stem>-<hash>.net.xml unless that file exists, then remove older
    builds of the same stem. The output appears atomically (written to a temp file, renamed)."""
    digest = hashlib.sha256("\0".join(options).encode())
    for option, path in inputs:
        digest.update(f"\0{option}\0{path.name}\0".encode() + path.read_bytes())
    out = cache_dir / f"{stem}-{digest.hexdigest()[:12]}.net.xml"
    if out.is_file():
        return out
    args = [arg for option in dict.fromkeys(o for o, _ in inputs)
            for arg in (option, ",".join(str(p) for o, p in inputs if o == option))]
    cache_dir.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(dir=cache_dir, prefix=f".{stem}-", suffix=".net.xml")
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        run = subprocess.run([str(netconvert_binary()), *args, *options, "--output-file", str(tmp)],
                             capture_output=True, text=True)
        if run.returncode != 0:
            raise NetError(f"netconvert failed on {subject}: {_first_error(run.stderr)}")
        tmp.chmod(0o644)  # mkstemp makes it private
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)
    for old in cache_dir.glob(f"{stem}-*.net.xml"):
        if old != out:
            old.unlink(missing_ok=True)
    return out


def _first_error(stderr: str) -> str:
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    return next((line for line in lines if line.startswith("Error:")), lines[0] if lines else "no output")


def _existing(path: Path) -> Path:
    if not path.is_file():
        raise NetError(f"net file not found: {path}")
    return path


def _read_net(path: Path, **options: bool) -> sumolib.net.Net:
    """The sumolib net of path; NetError if it is not a readable SUMO net with edges."""
    try:
        net = sumolib.net.readNet(str(path), **options)
    except Exception as exc:  # sumolib raises SAX, key and value errors alike
        detail = str(exc).splitlines()[0] if str(exc) else ""
        raise NetError(f"cannot read net {path}: {type(exc).__name__} {detail}".rstrip()) from exc
    if not net.getEdges():
        raise NetError(f"cannot read net {path}: it has no edges")
    return net
