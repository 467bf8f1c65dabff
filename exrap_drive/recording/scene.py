"""Foxglove well-known messages: the episode as a picture (SceneUpdate, FrameTransform, Log).

Built from an environment's `layout()` (static geometry, once) and its per-step snapshot and
poses; the simulators know nothing of Foxglove.
"""

from __future__ import annotations

import math
from typing import Any

ZERO = {"sec": 0, "nsec": 0}
IDENTITY = {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
LOG_INFO, LOG_WARNING = 2, 3  # foxglove.LogLevel


def stamp(ns: int) -> dict[str, int]:
    return {"sec": int(ns // 1_000_000_000), "nsec": int(ns % 1_000_000_000)}


def _pose(x: float, y: float, z: float = 0.0, yaw_deg: float = 0.0) -> dict:
    half = math.radians(yaw_deg) / 2.0
    return {"position": {"x": float(x), "y": float(y), "z": float(z)},
            "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(half), "w": math.cos(half)}}


def _rgba(rgb, a: float = 1.0) -> dict:
    r, g, b = (c / 255.0 for c in rgb)
    return {"r": r, "g": g, "b": b, "a": float(a)}


def _entity(ns: int, eid: str, **prims) -> dict:
    out = {"timestamp": stamp(ns), "frame_id": "world", "id": eid, "lifetime": ZERO,
           "frame_locked": False, "metadata": []}
    for k in ("arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"):
        out[k] = prims.get(k, [])
    return out


def _cube(x, y, z, sx, sy, sz, colour, yaw=0.0) -> dict:
    return {"pose": _pose(x, y, z, yaw), "size": {"x": float(sx), "y": float(sy), "z": float(sz)},
            "color": colour}


def _text(x, y, z, text, size=12.0) -> dict:
    return {"pose": _pose(x, y, z), "billboard": True, "font_size": size, "scale_invariant": True,
            "color": {"r": 1.0, "g": 1.0, "b": 1.0, "a": 1.0}, "text": text}


def _line(points, colour, thickness=4.0) -> dict:
    return {"type": 0, "pose": _pose(0, 0), "thickness": thickness, "scale_invariant": False,
            "points": [{"x": float(x), "y": float(y), "z": 0.0} for x, y in points],
            "color": colour, "colors": [], "indices": []}


# -- household: rooms on a grid, furniture inside, objects on furniture ----------------------
ROOM = 8.0  # [m] side of a drawn room


def house_positions(layout: dict) -> tuple[dict, dict]:
    rooms = {r: ((i % 3) * (ROOM + 2), (i // 3) * (ROOM + 2)) for i, r in enumerate(layout["rooms"])}
    furn: dict[str, tuple[float, float]] = {}
    per_room: dict[str, int] = {}
    for f, r in sorted(layout["furniture_room"].items()):
        k = per_room.get(r, 0)
        per_room[r] = k + 1
        x0, y0 = rooms[r]
        furn[f] = (x0 + 1.2 + (k % 4) * 1.8, y0 + 1.2 + (k // 4) * 1.8)
    return rooms, furn


def scene_static(layout: dict, ns: int = 0) -> dict:
    """The parts that never move, published once (lifetime 0: kept until replaced)."""
    entities = []
    if layout["kind"] == "roads":
        grey = _rgba((90, 90, 90))
        entities.append(_entity(ns, "roads", lines=[_line(pts, grey, 3.0) for pts in layout["edges"].values()]))
    else:
        rooms, furn = house_positions(layout)
        floor = _rgba((70, 70, 80), 0.6)
        cubes = [_cube(x + ROOM / 2, y + ROOM / 2, -0.05, ROOM, ROOM, 0.1, floor) for x, y in rooms.values()]
        texts = [_text(x + ROOM / 2, y + ROOM - 0.5, 0.5, r) for r, (x, y) in rooms.items()]
        cubes += [_cube(x, y, 0.3, 1.2, 1.2, 0.6, _rgba((150, 110, 60))) for x, y in furn.values()]
        texts += [_text(x, y - 0.8, 0.8, f, 9.0) for f, (x, y) in furn.items()]
        entities.append(_entity(ns, "house", cubes=cubes, texts=texts))
    return {"deletions": [], "entities": entities}


def scene_step(layout: dict, snapshot: dict, poses: dict, ns: int) -> dict:
    """What changes each step: calls, vehicles and the ego (drive); objects and agent (home)."""
    entities = []
    if layout["kind"] == "roads":
        cubes, texts = [], []
        calls = snapshot.get("calls", {})
        for name, b in layout["buildings"].items():
            calling = calls.get(name) == "calling"
            x, y = b["xy"]
            cubes.append(_cube(x, y, 6.0 if calling else 3.0, 14, 14, 12.0 if calling else 6.0,
                               _rgba(b["colour"], 1.0 if calling else 0.35)))
            texts.append(_text(x, y, 16.0, f"{name}: CALLING" if calling else name))
        entities.append(_entity(ns, "buildings", cubes=cubes, texts=texts))
        traffic = [_cube(x, y, 0.8, 4.5, 2.0, 1.6, _rgba((200, 200, 200)), 90.0 - a)
                   for _, x, y, a in poses.get("vehicles", [])]
        entities.append(_entity(ns, "traffic", cubes=traffic))
        if poses.get("fleet"):  # every vehicle in its colour, with its number and cargo
            from exrap_drive.recording.render import fleet_colour

            for k, ((x, y, a), v) in enumerate(zip(poses["fleet"], snapshot.get("fleet", []))):
                cargo = ",".join(g.replace("goods_", "") for g in v.get("cargo", []))
                entities.append(_entity(ns, f"ego{k + 1}", cubes=[_cube(x, y, 1.0, 5.0, 2.4, 2.0,
                                                                        _rgba(fleet_colour(k)), 90.0 - a)],
                                        texts=[_text(x, y, 5.0, f"{k + 1} [{cargo}]" if cargo else f"{k + 1}")]))
        elif poses.get("ego"):
            x, y, a = poses["ego"]
            cargo = ",".join(g.replace("goods_", "") for g in snapshot.get("cargo", []))
            entities.append(_entity(ns, "ego", cubes=[_cube(x, y, 1.0, 5.0, 2.4, 2.0, _rgba((255, 0, 255)), 90.0 - a)],
                                    texts=[_text(x, y, 5.0, f"ego [{cargo}]" if cargo else "ego")]))
    else:
        rooms, furn = house_positions(layout)
        spheres, texts = [], []
        for k, (obj, (_rel, f)) in enumerate(sorted(snapshot.get("place", {}).items())):
            x, y = furn[f]
            spheres.append({"pose": _pose(x + 0.3 * (k % 3), y + 0.3, 0.9), "size": {"x": 0.5, "y": 0.5, "z": 0.5},
                            "color": _rgba((60, 160, 230))})
            texts.append(_text(x + 0.3 * (k % 3), y + 0.3, 1.4, obj, 8.0))
        states: dict[str, list[str]] = {}
        for table in ("power", "door"):
            for f, v in snapshot.get(table, {}).items():
                states.setdefault(f, []).append(v)
        for f, vs in sorted(states.items()):
            x, y = furn[f]
            texts.append(_text(x, y + 0.8, 1.0, "/".join(vs), 8.0))
        entities.append(_entity(ns, "objects", spheres=spheres, texts=texts))
        x0, y0 = rooms[snapshot["agent_room"]]
        x, y = furn.get(snapshot.get("near") or "", (x0 + ROOM / 2, y0 + ROOM / 2))
        label = "agent" + (f" holds {snapshot['holding']}" if snapshot.get("holding") else "")
        entities.append(_entity(ns, "agent", cubes=[_cube(x - 0.6, y - 0.6, 0.9, 0.8, 0.8, 1.8, _rgba((255, 0, 255)))],
                                texts=[_text(x - 0.6, y - 0.6, 2.2, label, 10.0)]))
    return {"deletions": [], "entities": entities}


def agent_transform(layout: dict, snapshot: dict, poses: dict, ns: int) -> dict:
    """world -> agent frame (the ego's pose; the household agent at its room or furniture)."""
    if layout["kind"] == "roads":
        x, y, a = poses.get("ego", [0.0, 0.0, 0.0])
        rot = _pose(0, 0, 0, 90.0 - a)["orientation"]
    else:
        rooms, furn = house_positions(layout)
        x0, y0 = rooms[snapshot["agent_room"]]
        x, y = furn.get(snapshot.get("near") or "", (x0 + ROOM / 2, y0 + ROOM / 2))
        rot = IDENTITY
    return {"timestamp": stamp(ns), "parent_frame_id": "world", "child_frame_id": "agent",
            "translation": {"x": float(x), "y": float(y), "z": 0.0}, "rotation": rot}


def log_message(ns: int, text: str, level: int = LOG_INFO) -> dict[str, Any]:
    return {"timestamp": stamp(ns), "level": level, "message": text, "name": "exrap-drive",
            "file": "", "line": 0}
