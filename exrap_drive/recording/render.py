"""Pictures without a display: episodes rendered from their logs.

Drive: the SUMO network's lane shapes (sumolib) become a highway-env road; the ego and the
background vehicles come from `/world/poses`, calls and cargo from `/world/truth`, the skill
from `/agent/skill`. highway-env's own graphics draw roads and vehicles on a plain
pygame.Surface: no window and no SDL_VIDEODRIVER trick (the black-frame trap of HighwayEnv
#114); the static road layer is drawn once and blitted. Home: a floor plan (rooms, furniture,
objects, the agent) drawn with pygame. Frames go to GIF (imageio + pillow) or MP4
(imageio-ffmpeg's bundled encoder, no system ffmpeg).
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from exrap_drive.errors import InputError
from exrap_drive.recording import topics
from exrap_drive.recording.reader import read_log

BG = (52, 70, 52)  # ground between the roads
EGO = (255, 0, 255)
TRAFFIC = (210, 210, 210)


def _pygame():
    import os

    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame

    pygame.font.init()
    return pygame


class _Steps:
    """Per-step records of an episode log, keyed by step."""

    def __init__(self, path: Path):
        log = read_log(path)
        self.meta = log.metadata.get("episode", {})
        self.scenario = json.loads(log.attachments.get("scenario.json", b"{}") or b"{}")
        self.layout = None
        self.steps: dict[int, dict[str, Any]] = {}
        for m in log.messages:
            if m.topic == topics.SCENE and m.log_time == 0 and self.layout is None:
                self.layout = m.json()
            if m.topic in (topics.POSES, topics.TRUTH, topics.SKILL):
                d = m.json()
                rec = self.steps.setdefault(d["t"], {"sim_s": m.log_time / 1e9})
                rec[m.topic] = d
        self.env = self.meta.get("env", "")


class DriveRenderer:
    """Draws drive frames; `follow="ego"` keeps the ego centred at a closer zoom."""

    def __init__(self, network_folder: str | Path, size=(800, 800), follow: str = "ego"):
        from highway_env.road.graphics import LaneGraphics, WorldSurface
        from highway_env.road.lane import LineType, PolyLaneFixedWidth
        from highway_env.road.road import Road, RoadNetwork

        from exrap_drive.envs.sumo.network import load_network

        self.pg = pg = _pygame()
        self.net = load_network(network_folder)
        self.size = size
        self.follow = follow
        xs = [x for pts in self.net.shapes.values() for x, _ in pts]
        ys = [-y for pts in self.net.shapes.values() for _, y in pts]
        margin = 40.0
        self.x0, self.y0 = min(xs) - margin, min(ys) - margin
        span = max(max(xs) - min(xs), max(ys) - min(ys)) + 2 * margin
        fit = min(size) / span
        # [px/m]: the whole network, or about 220 m around the ego
        self.scale = min(size) / 220.0 if follow == "ego" else fit
        rn = RoadNetwork()
        for e, pts in self.net.shapes.items():
            rn.add_lane(f"{e}:0", f"{e}:1", PolyLaneFixedWidth(
                [(x, -y) for x, y in pts], width=3.2, line_types=(LineType.CONTINUOUS, LineType.NONE)))
        self.road = Road(rn, vehicles=[], np_random=np.random.default_rng(0))
        w = int(span * self.scale) + 1
        self.world = WorldSurface((w, w), 0, pg.Surface((w, w)))
        self.world.scaling = self.scale
        self.world.origin = np.array([self.x0, self.y0])
        self.world.fill(BG)
        asphalt = max(2, int(6.4 * self.scale))
        for pts in self.net.shapes.values():  # the tarmac, then highway-env's lane markings
            pg.draw.lines(self.world, (78, 78, 84), False, [self.world.vec2pix((x, -y)) for x, y in pts], asphalt)
        for pts in self.net.shapes.values():  # junction areas (internal lanes are not drawn)
            for x, y in (pts[0], pts[-1]):
                pg.draw.circle(self.world, (78, 78, 84), self.world.vec2pix((x, -y)), asphalt)
        for lanes in rn.graph.values():  # highway-env's lane markings (RoadGraphics would fill)
            for lane_list in lanes.values():
                for lane in lane_list:
                    LaneGraphics.display(lane, self.world)
        self.font = pg.font.Font(None, 22)

    def frame(self, rec: dict[str, Any]) -> np.ndarray:
        from highway_env.road.graphics import WorldSurface
        from highway_env.vehicle.graphics import VehicleGraphics
        from highway_env.vehicle.kinematics import Vehicle

        pg = self.pg
        poses = rec.get(topics.POSES, {})
        state = rec.get(topics.TRUTH, {}).get("state", {})
        skill = rec.get(topics.SKILL, {}).get("skill", "")
        view = WorldSurface(self.size, 0, pg.Surface(self.size))
        view.scaling = self.scale
        if self.follow == "ego" and poses.get("ego"):
            ex, ey = poses["ego"][0], -poses["ego"][1]
            view.origin = np.array([ex - self.size[0] / 2 / self.scale, ey - self.size[1] / 2 / self.scale])
        else:
            view.origin = np.array([self.x0, self.y0])
        view.fill(BG)
        off = (view.origin - np.array([self.x0, self.y0])) * self.scale
        view.blit(self.world, (-int(off[0]), -int(off[1])))  # only the visible window is copied
        calls = state.get("calls", {})
        r = max(5, int(9 * self.scale))
        for b in self.net.buildings.values():
            cx, cy = view.vec2pix((b.xy[0], -b.xy[1]))
            pg.draw.rect(view, b.colour, (cx - r, cy - r, 2 * r, 2 * r))
            if calls.get(b.name) == "calling":  # a visible mark while it calls
                pg.draw.rect(view, (255, 255, 0), (cx - r - 4, cy - r - 4, 2 * r + 8, 2 * r + 8), 3)
                view.blit(self.font.render("CALL", True, (255, 255, 0)), (cx + r + 6, cy - r))
        drawn = [("", *v[1:]) for v in poses.get("vehicles", [])]
        if poses.get("ego"):
            drawn.append(("ego", *poses["ego"]))
        for vid, x, y, a in drawn:
            # SUMO: angle clockwise from north, y up; the surface: y down, heading from +x.
            rad = math.radians(a)
            # road=None: no closest-lane search per vehicle (a spline projection on every lane)
            veh = Vehicle(None, np.array([x, -y]), heading=math.atan2(-math.cos(rad), math.sin(rad)))
            veh.color = EGO if vid == "ego" else TRAFFIC
            VehicleGraphics.display(veh, view, offscreen=True)
        if poses.get("ego"):  # ring the ego so it stands out at any zoom
            pg.draw.circle(view, EGO, view.vec2pix((poses["ego"][0], -poses["ego"][1])),
                           max(9, int(6 * self.scale)), 2)
        cargo = ", ".join(g.replace("goods_", "") for g in state.get("cargo", [])) or "empty"
        lines = [f"t={rec.get('t', '?')}  {rec.get('sim_s', 0):.0f} s sim", f"skill: {skill}",
                 f"cargo: {cargo}"]
        pg.draw.rect(view, (0, 0, 0), (0, 0, 300, 22 * len(lines) + 8))
        for i, text in enumerate(lines):
            view.blit(self.font.render(text, True, (255, 255, 255)), (8, 6 + 22 * i))
        return np.transpose(pg.surfarray.array3d(view), (1, 0, 2)).copy()


class HomeRenderer:
    """A floor plan per step: rooms on a grid, furniture, objects and the agent."""

    def __init__(self, size=(800, 800)):
        self.pg = _pygame()
        self.size = size
        self.font = self.pg.font.Font(None, 20)
        self.big = self.pg.font.Font(None, 24)

    def frame(self, rec: dict[str, Any], layout: dict) -> np.ndarray:
        from exrap_drive.recording.scene import ROOM, house_positions

        pg = self.pg
        view = pg.Surface(self.size)
        view.fill(BG)
        rooms, furn = house_positions(layout)
        k = min(self.size) / (3 * (ROOM + 2))  # [px/m]
        state = rec.get(topics.TRUTH, {}).get("state", {})
        for r, (x, y) in rooms.items():
            colour = (90, 90, 120) if r == state.get("agent_room") else (65, 65, 80)
            pg.draw.rect(view, colour, (int(x * k), int(y * k), int(ROOM * k), int(ROOM * k)))
            view.blit(self.big.render(r, True, (230, 230, 230)), (int(x * k) + 4, int(y * k) + 4))
        for f, (x, y) in furn.items():
            pg.draw.rect(view, (150, 110, 60), (int(x * k) - 10, int(y * k) - 8, 20, 16))
            view.blit(self.font.render(f, True, (220, 200, 160)), (int(x * k) - 10, int(y * k) + 9))
        for i, (obj, (_rel, f)) in enumerate(sorted(state.get("place", {}).items())):
            x, y = furn[f]
            pg.draw.circle(view, (60, 160, 230), (int(x * k) + 12 + 4 * (i % 3), int(y * k) - 10), 5)
        x0, y0 = rooms.get(state.get("agent_room", ""), (0, 0))
        ax, ay = furn.get(state.get("near") or "", (x0 + ROOM / 2, y0 + ROOM / 2))
        pg.draw.circle(view, EGO, (int(ax * k) - 14, int(ay * k) - 14), 8)
        skill = rec.get(topics.SKILL, {}).get("skill", "")
        held = state.get("holding") or "nothing"
        view.blit(self.big.render(f"t={rec.get('t')}  skill: {skill}  holds: {held}", True, (255, 255, 255)),
                  (8, self.size[1] - 28))
        return np.transpose(pg.surfarray.array3d(view), (1, 0, 2)).copy()


def render_log(path: str | Path, out: str | Path, fps: float = 4.0, size=(800, 800), follow: str = "ego",
               start: float | None = None, end: float | None = None) -> dict[str, Any]:
    """Render an episode log to a GIF or MP4 (start/end in simulated seconds, inclusive).
    Returns figures (frames, seconds per frame)."""
    import time

    path, out = Path(path), Path(out)
    if not path.is_file():
        raise InputError(f"log {path} not found")
    if out.suffix.lower() not in (".gif", ".mp4"):
        raise InputError(f"-o must end in .gif or .mp4, got {out.name!r}")
    steps = _Steps(path)
    ts = sorted(t for t, rec in steps.steps.items()
                if (start is None or rec["sim_s"] >= start) and (end is None or rec["sim_s"] <= end))
    if not ts:
        raise InputError(f"{path}: no steps to render in the chosen range")
    if steps.env == "drive":
        net = steps.scenario.get("network") or str(Path(__file__).resolve().parents[2] / "networks" / "grid5x5")
        if not Path(net).is_dir():
            raise InputError(f"{path} names network {net}, which is not here; render needs its folder")
        renderer = DriveRenderer(net, size, follow)
        draw = lambda rec: renderer.frame(rec)  # noqa: E731
    else:
        layout = _home_layout(steps)
        renderer = HomeRenderer(size)
        draw = lambda rec: renderer.frame(rec, layout)  # noqa: E731
    t0 = time.perf_counter()
    frames = [draw({**steps.steps[t], "t": t}) for t in ts]
    per_frame = (time.perf_counter() - t0) / len(frames)
    write_animation(frames, out, fps)
    return {"frames": len(frames), "s_per_frame": per_frame, "out": str(out)}


def _home_layout(steps: _Steps) -> dict:
    """The household layout: rooms and furniture of the episode's setting."""
    from home_sim.world import make_house

    setting = int(steps.meta.get("setting", 0))
    house, _ = make_house(setting, steps.meta.get("profile") or "virtualhome")
    return {"kind": "house", "rooms": house.rooms, "furniture_room": dict(sorted(house.furniture_room.items()))}


def write_animation(frames: list[np.ndarray], out: Path, fps: float) -> None:
    import imageio.v2 as imageio

    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix.lower() == ".gif":
        imageio.mimsave(out, frames, duration=1000.0 / fps, loop=0)
    else:
        with imageio.get_writer(out, fps=fps, codec="libx264", quality=7, macro_block_size=16) as w:
            for f in frames:
                w.append_data(f)


def png_bytes(frame: np.ndarray) -> bytes:
    import imageio.v2 as imageio

    buf = io.BytesIO()
    imageio.imwrite(buf, frame, format="png")
    return buf.getvalue()
