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
# A fleet's vehicles, vehicle 1 first (the drive world's FLEET_COLOURS; magenta is the single ego's).
FLEET = ((255, 0, 255), (0, 170, 255), (255, 140, 0), (0, 200, 90), (150, 80, 255), (230, 40, 40),
         (0, 200, 200), (160, 110, 40))


def fleet_colour(k: int) -> tuple[int, int, int]:
    return FLEET[k % len(FLEET)]


def _egos(poses: dict) -> list:
    """The ego's pose, or every fleet vehicle's."""
    if poses.get("fleet"):
        return list(poses["fleet"])
    return [poses["ego"]] if poses.get("ego") else []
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
                if m.topic == topics.SKILL and "vehicle" in d:  # a fleet: one per vehicle, kept in order
                    first = rec.setdefault(m.topic, {**d, "fleet": []})
                    first["fleet"].append(d.get("skill", ""))
                    continue
                rec[m.topic] = d
        self.env = self.meta.get("env", "")


MIN_FIT = 0.2  # [px/m]: under this the whole network does not fit legibly; auto follows the ego
PANEL_BG = (18, 20, 24)
DUE = (255, 214, 40)
WAITING = (150, 156, 165)
FURNITURE = (150, 110, 60)
OBJECTS = (120, 190, 245)
# What the frame's marks mean, drawn in the panel (glyph, colour, text).
DRIVE_LEGEND = [("ring", EGO, "ego"), ("dot", TRAFFIC, "traffic"), ("square", (128, 128, 128), "building"),
                ("frame", DUE, "calling")]
HOME_LEGEND = [("disc", EGO, "agent"), ("square", FURNITURE, "furniture (state)"),
               ("text", OBJECTS, "objects on/in it"), ("frame", EGO, "agent's room")]


def ui_font(pg, px: int):
    """The frames' font at the size pygame's default font has at `px`: DejaVu Sans, shipped with
    matplotlib (a dependency, so the same file and the same pixels on every machine). pygame's
    own freesansbold spaces letters badly at these sizes ("bookshel f", "goods f rom")."""
    import matplotlib

    path = Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf"
    if not path.is_file():
        return pg.font.Font(None, px)
    # pygame scales its default font by 0.6875; DejaVu Sans is a little wider, so a little less
    return pg.font.Font(str(path), max(6, round(px * 0.65)))


def task_labels(tasks: list[dict]) -> list[tuple[str, str, list[int]]]:
    """Per instruction: (its text, a compact form "if orange is calling -> goods_orange at
    purple", the indices of its tasks); one line even where an instruction has several tasks."""
    out: dict[str, tuple[str, str, list[int]]] = {}
    for i, t in enumerate(tasks):
        s, r, v, neg = (list(t.get("condition", [])) + ["", "", "", False])[:4]
        cond = f"{s} {'not ' if neg else ''}{r} {v}"
        goal = ", ".join(f"{g[0]}{' not' if len(g) > 3 and g[3] else ''} {g[1]} {g[2]}" for g in t.get("goal", []))
        text = t.get("instruction", "")
        if text in out:
            out[text][2].append(i)
        else:
            out[text] = (text, f"if {cond} -> {goal}", [i])
    return list(out.values())


def _legend_glyph(pg, view, glyph: str, colour, x: int, cy: int, r: int) -> None:
    """One legend glyph centred on row `cy` from `x`, 2r wide."""
    if glyph == "ring":
        pg.draw.circle(view, colour, (x + r, cy), r, 2)
    elif glyph == "dot":
        pg.draw.circle(view, colour, (x + r, cy), max(2, r // 2))
    elif glyph == "disc":
        pg.draw.circle(view, colour, (x + r, cy), r)
    elif glyph == "square":
        pg.draw.rect(view, colour, (x + 2, cy - r + 2, 2 * r - 4, 2 * r - 4))
    elif glyph == "frame":
        pg.draw.rect(view, (128, 128, 128), (x + 3, cy - r + 3, 2 * r - 6, 2 * r - 6))
        pg.draw.rect(view, colour, (x, cy - r, 2 * r, 2 * r), 2)


class _Panel:
    """The text panel below the picture: step, skill, what is carried or held, and the active
    instructions with which are due (a condition of theirs holds in the world now). It never
    covers the picture: the picture gets the rest of the frame."""

    def __init__(self, pg, size, tasks: list[dict] | None, extra_lines: int = 2):
        self.pg = pg
        self.size = size
        self.labels = task_labels(tasks or [])
        self.fs = int(max(13, min(20, min(size) / 34)))
        self.font = ui_font(pg, self.fs + 2)
        self.lh = self.fs + 1
        n = extra_lines + (1 + len(self.labels) if self.labels else 0)
        self.height = min(int(size[1] * 0.45), 8 + n * self.lh)

    def fit(self, text: str, width: int) -> str:
        return _fit(self.font, text, width)

    def draw(self, view, header: list[str], conditions: list[bool], text_width: int | None = None,
             legend: list[tuple[str, tuple[int, int, int], str]] = ()) -> None:
        """`legend`: (glyph, colour, text) drawn in one line under the header; glyph one of
        "ring", "dot", "square", "frame", "text" (the text itself in the colour)."""
        pg = self.pg
        w, h = self.size
        y0 = h - self.height
        pg.draw.rect(view, PANEL_BG, (0, y0, w, self.height))
        pg.draw.line(view, (90, 96, 104), (0, y0), (w, y0), 1)
        tw = (text_width or w) - 16
        y = y0 + 5
        for line in header:
            view.blit(self.font.render(self.fit(line, tw), True, (255, 255, 255)), (8, y))
            y += self.lh
        if legend:
            self._legend(view, legend, y, 8 + tw)
            y += self.lh
        if not self.labels:
            return
        due = [any(i < len(conditions) and conditions[i] for i in idx) for _t, _c, idx in self.labels]
        view.blit(self.font.render(self.fit(f"instructions ({sum(due)} of {len(due)} due now, in yellow):", tw),
                                   True, (200, 205, 212)), (8, y))
        y += self.lh
        room = max(0, (h - y) // self.lh)
        shown = len(self.labels) if room >= len(self.labels) else max(0, room - 1)
        indent = self.font.size("DUE ")[0]  # every instruction starts at one indent, due or not
        for (text, compact, _idx), is_due in zip(self.labels[:shown], due[:shown]):
            body = text if self.font.size(text)[0] <= tw - indent else compact
            if is_due:
                view.blit(self.font.render("DUE", True, DUE), (8, y))
            view.blit(self.font.render(self.fit(body, tw - indent), True, DUE if is_due else WAITING), (8 + indent, y))
            y += self.lh
        if shown < len(self.labels):
            rest = due[shown:]
            view.blit(self.font.render(self.fit(f"... and {len(rest)} more ({sum(rest)} due)", tw), True,
                                       DUE if any(rest) else WAITING), (8, y))

    def _legend(self, view, items, y: int, right: int) -> None:
        pg, font = self.pg, self.font
        r = max(4, self.lh // 2 - 1)
        x = 8
        text = font.render("legend:", True, (200, 205, 212))
        view.blit(text, (x, y))
        x += text.get_width() + 8
        for glyph, colour, label in items:
            surf = font.render(label, True, colour if glyph == "text" else (200, 205, 212))
            gw = 0 if glyph == "text" else 2 * r + 4
            if x + gw + surf.get_width() > right:
                break
            _legend_glyph(pg, view, glyph, colour, x, y + self.lh // 2, r)
            view.blit(surf, (x + gw, y))
            x += gw + surf.get_width() + 14


class DriveRenderer:
    """Draws drive frames: the map above, the text panel below.

    follow: "none" shows the whole network; "ego" keeps the ego centred at ~220 m across, with
    a minimap of the whole network in the panel; "auto" (the default of `logs render`) shows
    the whole network when it fits at MIN_FIT px/m or more, else follows the ego."""

    def __init__(self, network_folder: str | Path, size=(800, 800), follow: str = "auto",
                 tasks: list[dict] | None = None):
        from highway_env.road.graphics import LaneGraphics, WorldSurface
        from highway_env.road.lane import LineType, PolyLaneFixedWidth
        from highway_env.road.road import Road, RoadNetwork

        from exrap_drive.envs.sumo.network import load_network

        self.pg = pg = _pygame()
        self.net = load_network(network_folder)
        self.size = size
        self.panel = _Panel(pg, size, tasks)
        self.map_size = (size[0], size[1] - self.panel.height)
        xs = [x for pts in self.net.shapes.values() for x, _ in pts]
        ys = [-y for pts in self.net.shapes.values() for _, y in pts]
        margin = 40.0
        self.x0, self.y0 = min(xs) - margin, min(ys) - margin
        self.x1, self.y1 = max(xs) + margin, max(ys) + margin
        span_x, span_y = self.x1 - self.x0, self.y1 - self.y0
        fit = min(self.map_size[0] / span_x, self.map_size[1] / span_y)
        if follow == "auto":
            follow = "none" if fit >= MIN_FIT else "ego"
        self.follow = follow
        self.fit = fit
        # [px/m]: the whole network, or about 220 m around the ego
        self.scale = min(self.map_size) / 220.0 if follow == "ego" else fit
        rn = RoadNetwork()
        for e, pts in self.net.shapes.items():
            lane = _lane(PolyLaneFixedWidth, LineType, pts)
            if lane is not None:  # a lane under a metre is tarmac only (highway-env refuses it)
                rn.add_lane(f"{e}:0", f"{e}:1", lane)
        self.road = Road(rn, vehicles=[], np_random=np.random.default_rng(0))
        self.world = _RoadLayer(pg, self.net.shapes, rn, (self.x0, self.y0), self.scale,
                                (int(span_x * self.scale) + 1, int(span_y * self.scale) + 1),
                                LaneGraphics, WorldSurface)
        self.font = ui_font(pg, int(max(14, min(20, min(size) / 36))) + 2)
        self.minimap = self._minimap() if self.follow == "ego" else None

    def _minimap(self):
        """The whole network, small, for the panel's right end (follow=ego)."""
        pg = self.pg
        side = max(40, self.panel.height - 10)
        span = max(self.x1 - self.x0, self.y1 - self.y0)
        k = side / span
        surf = pg.Surface((side, side))
        surf.fill((40, 52, 40))
        for pts in self.net.shapes.values():
            pg.draw.lines(surf, (120, 120, 128), False,
                          [((x - self.x0) * k, (-y - self.y0) * k) for x, y in pts], 1)
        for b in self.net.buildings.values():
            pg.draw.rect(surf, b.colour, ((b.xy[0] - self.x0) * k - 2, (-b.xy[1] - self.y0) * k - 2, 5, 5))
        return surf, k

    def frame(self, rec: dict[str, Any]) -> np.ndarray:
        from highway_env.road.graphics import WorldSurface

        pg = self.pg
        poses = rec.get(topics.POSES, {})
        truth = rec.get(topics.TRUTH, {})
        state = truth.get("state", {})
        skill = rec.get(topics.SKILL, {}).get("skill", "")
        frame = pg.Surface(self.size)
        frame.fill(PANEL_BG)
        view = WorldSurface(self.map_size, 0, pg.Surface(self.map_size))
        view.scaling = self.scale
        view.origin = self.view_origin(poses)
        view.fill(BG)
        off = (view.origin - np.array([self.x0, self.y0])) * self.scale
        self.world.blit_onto(view, int(round(off[0])), int(round(off[1])))  # only the visible window
        self._vehicles(view, poses)
        self._buildings(view, state.get("calls", {}), self._ring_rect(view, poses))
        self._ego_ring(view, poses, state)
        frame.blit(view, (0, 0))
        cargo = ", ".join(g.replace("goods_", "") for g in state.get("cargo", [])) or "empty"
        steps = rec.get("steps")
        header = [f"t={rec.get('t', '?')}{f'/{steps}' if steps else ''}   {rec.get('sim_s', 0):.0f} s simulated   "
                  f"skill: {skill}   cargo: {cargo}"]
        if state.get("fleet"):  # a fleet: each vehicle's number, skill and cargo
            skills = rec.get(topics.SKILL, {}).get("fleet") or []
            header = [f"t={rec.get('t', '?')}{f'/{steps}' if steps else ''}   {rec.get('sim_s', 0):.0f} s simulated"
                      f"   fleet of {len(state['fleet'])}",
                      "   ".join(f"{k + 1}: {skills[k] if k < len(skills) else '?'} "
                                 f"[{', '.join(g.replace('goods_', '') for g in v.get('cargo', [])) or 'empty'}]"
                                 for k, v in enumerate(state["fleet"]))]
        mm_w = 0
        if self.minimap is not None:
            surf, k = self.minimap
            mm_w = surf.get_width() + 10
        self.panel.draw(frame, header, truth.get("conditions", []), self.size[0] - mm_w, legend=DRIVE_LEGEND)
        if self.minimap is not None:
            surf, k = self.minimap
            mm = surf.copy()
            if poses.get("ego"):
                pg.draw.circle(mm, EGO, ((poses["ego"][0] - self.x0) * k, (-poses["ego"][1] - self.y0) * k), 3)
                half = self.map_size[0] / 2 / self.scale * k, self.map_size[1] / 2 / self.scale * k
                c = ((poses["ego"][0] - self.x0) * k, (-poses["ego"][1] - self.y0) * k)
                pg.draw.rect(mm, (255, 255, 255), (c[0] - half[0], c[1] - half[1], 2 * half[0], 2 * half[1]), 1)
            frame.blit(mm, (self.size[0] - surf.get_width() - 5, self.size[1] - self.panel.height + 5))
        return np.transpose(pg.surfarray.array3d(frame), (1, 0, 2)).copy()

    def view_origin(self, poses: dict) -> np.ndarray:
        """The world point [m] (y flipped) at the map's top-left corner: the ego centred, or
        the whole network centred."""
        if self.follow == "ego" and poses.get("ego"):
            cx, cy = poses["ego"][0], -poses["ego"][1]
        else:
            cx, cy = (self.x0 + self.x1) / 2, (self.y0 + self.y1) / 2
        return np.array([cx - self.map_size[0] / 2 / self.scale, cy - self.map_size[1] / 2 / self.scale])

    def to_pixel(self, poses: dict, x: float, y: float) -> tuple[int, int]:
        """Where world point (x, y) [m, SUMO's y up] lands in the frame."""
        o = self.view_origin(poses)
        return int((x - o[0]) * self.scale), int((-y - o[1]) * self.scale)

    def _vehicles(self, view, poses: dict) -> None:
        from highway_env.vehicle.graphics import VehicleGraphics
        from highway_env.vehicle.kinematics import Vehicle

        pg = self.pg
        w, h = view.get_size()
        ox, oy = view.origin
        m = 10.0  # [m] a car partly in view is drawn
        x_lo, x_hi, y_lo, y_hi = ox - m, ox + w / self.scale + m, oy - m, oy + h / self.scale + m
        drawn = [("", *v[1:]) for v in poses.get("vehicles", []) if x_lo <= v[1] <= x_hi and y_lo <= -v[2] <= y_hi]
        for k, pose in enumerate(_egos(poses)):
            drawn.append((f"ego{k}", *pose))
        for vid, x, y, a in drawn:
            colour = fleet_colour(int(vid[3:])) if vid.startswith("ego") else TRAFFIC
            if self.scale < 1.5:  # a car would be a pixel: a dot instead
                pg.draw.circle(view, colour, view.vec2pix((x, -y)), 4 if vid == "ego" else 2)
                continue
            # SUMO: angle clockwise from north, y up; the surface: y down, heading from +x.
            rad = math.radians(a)
            # road=None: no closest-lane search per vehicle (a spline projection on every lane)
            veh = Vehicle(None, np.array([x, -y]), heading=math.atan2(-math.cos(rad), math.sin(rad)))
            veh.color = colour
            VehicleGraphics.display(veh, view, offscreen=True)

    def _ring_radius(self) -> int:
        return max(9, int(6 * self.scale))

    def _ring_rect(self, view, poses: dict):
        """Where the ego's ring is, for the labels to keep clear of (None without an ego; a
        fleet's vehicle 1)."""
        if not poses.get("ego"):
            return None
        cx, cy = view.vec2pix((poses["ego"][0], -poses["ego"][1]))
        r = self._ring_radius() + 2
        return self.pg.Rect(cx - r, cy - r, 2 * r, 2 * r)

    def _ego_ring(self, view, poses: dict, state: dict | None = None) -> None:
        """Ring the ego so it stands out at any zoom: drawn last, over everything, in magenta
        with a dark edge either side so that it shows on a label's black box and on tarmac alike;
        in a fleet each vehicle in its own colour, with its number and cargo beside the ring."""
        egos = _egos(poses)
        fleet = (state or {}).get("fleet") or []
        for k, pose in enumerate(egos):
            colour = fleet_colour(k)
            c = view.vec2pix((pose[0], -pose[1]))
            if self.scale < 1.5:
                self.pg.draw.circle(view, colour, c, 4)
            r = self._ring_radius()
            self.pg.draw.circle(view, (20, 20, 20), c, r + 2, 1)
            self.pg.draw.circle(view, colour, c, r + 1, 3)
            self.pg.draw.circle(view, (20, 20, 20), c, r - 2, 1)
            if len(egos) > 1:
                cargo = ",".join(g.replace("goods_", "") for g in fleet[k].get("cargo", [])) if k < len(fleet) else ""
                label = self.font.render(f"{k + 1}" + (f" [{cargo}]" if cargo else ""), True, colour, (20, 20, 20))
                view.blit(label, (c[0] + r + 4, c[1] - label.get_height() // 2))

    def _buildings(self, view, calls: dict, keep_clear=None) -> None:
        """Squares in the buildings' colours with their names beside (right, left, above or
        below: the first place that covers no other square, no other name and not the ego's
        ring `keep_clear`); a yellow frame and CALL while one calls."""
        pg = self.pg
        r = max(5, min(14, int(9 * self.scale)))
        w, h = view.get_size()
        placed = []
        todo = []
        for b in self.net.buildings.values():
            cx, cy = view.vec2pix((b.xy[0], -b.xy[1]))
            if not (-60 < cx < w + 60 and -30 < cy < h + 30):
                continue
            calling = calls.get(b.name) == "calling"
            pg.draw.rect(view, b.colour, (cx - r, cy - r, 2 * r, 2 * r))
            pg.draw.rect(view, (235, 235, 235), (cx - r, cy - r, 2 * r, 2 * r), 1)  # shows a black building
            if calling:  # a visible mark while it calls
                pg.draw.rect(view, DUE, (cx - r - 4, cy - r - 4, 2 * r + 8, 2 * r + 8), 3)
            placed.append(pg.Rect(cx - r - 4, cy - r - 4, 2 * r + 8, 2 * r + 8))
            todo.append((b, cx, cy, calling))
        if keep_clear is not None:
            placed.append(keep_clear)
        self.label_rects: dict[str, Any] = {}  # building -> its label's box, for tests
        for b, cx, cy, calling in todo:
            label = self.font.render(b.name + (" CALL" if calling else ""), True, DUE if calling else (255, 255, 255))
            lw, lh = label.get_size()
            spots = [(cx + r + 6, cy - lh // 2), (cx - r - 6 - lw, cy - lh // 2), (cx - lw // 2, cy - r - 6 - lh),
                     (cx - lw // 2, cy + r + 6)]
            rects = [pg.Rect(min(max(x, 0), w - lw), min(max(y, 0), h - lh), lw, lh).inflate(4, 2) for x, y in spots]
            own = pg.Rect(cx - r - 4, cy - r - 4, 2 * r + 8, 2 * r + 8)
            free = [rc for rc in rects if rc.collidelist([p for p in placed if p != own]) < 0]
            rc = (free or rects)[0]
            placed.append(rc)
            self.label_rects[b.name] = rc
            pg.draw.rect(view, (0, 0, 0), rc)
            view.blit(label, (rc.x + 2, rc.y + 1))


MAX_LAYER_PX = 4096  # a road layer larger than this a side is drawn in tiles, as the view needs them
TILE_PX = 1024
MAX_TILES = 48  # tiles kept (~200 MB at most): the ego's neighbourhood over a film


def _lane(poly_lane, line_type, pts):
    """A highway-env lane along a SUMO shape, or None where highway-env cannot make one (shorter
    than its 1 m sample distance, or a shape of one point)."""
    clean = [pts[0]] + [q for p, q in zip(pts, pts[1:]) if math.dist(p, q) > 1e-3] if pts else []
    if len(clean) < 2 or sum(math.dist(p, q) for p, q in zip(clean, clean[1:])) < 1.5:
        return None
    try:
        return poly_lane([(x, -y) for x, y in clean], width=3.2, line_types=(line_type.CONTINUOUS, line_type.NONE))
    except (ValueError, ZeroDivisionError, IndexError):
        return None


class _RoadLayer:
    """The static roads at the view's scale: one surface when it is small enough, else tiles of
    TILE_PX drawn when a frame first needs them (a city at 3.6 px/m would be a surface of
    tens of thousands of pixels a side, more than SDL allows or memory holds)."""

    def __init__(self, pg, shapes, rn, origin, scale, size, lane_graphics, world_surface):
        self.pg, self.shapes, self.rn, self.origin, self.scale = pg, shapes, rn, origin, scale
        self.size = size
        self.lane_graphics, self.world_surface = lane_graphics, world_surface
        self.tiled = max(size) > MAX_LAYER_PX
        self.asphalt = max(2, int(6.4 * scale))
        self._tiles: dict[tuple[int, int], Any] = {}
        # which edges touch which tile: boxes in layer pixels
        self._lanes = {f"{e}": [ln for lanes in rn.graph.get(f"{e}:0", {}).values() for ln in lanes]
                       for e in shapes}
        self._boxes = {}
        for e, pts in shapes.items():
            xs = [(x - origin[0]) * scale for x, _ in pts]
            ys = [(-y - origin[1]) * scale for _, y in pts]
            pad = self.asphalt + 4
            self._boxes[e] = (min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad)
        if not self.tiled:
            self.whole = self._draw(0, 0, size)

    def _draw(self, px: int, py: int, size: tuple[int, int]):
        """The roads inside the layer rectangle (px, py, size)."""
        pg = self.pg
        surf = self.world_surface(size, 0, pg.Surface(size))
        surf.scaling = self.scale
        surf.origin = np.array([self.origin[0] + px / self.scale, self.origin[1] + py / self.scale])
        surf.fill(BG)
        x1, y1 = px + size[0], py + size[1]
        edges = [e for e, (a, b, c, d) in self._boxes.items() if c >= px and a <= x1 and d >= py and b <= y1]
        for e in edges:  # the tarmac, then highway-env's lane markings
            pg.draw.lines(surf, (78, 78, 84), False, [surf.vec2pix((x, -y)) for x, y in self.shapes[e]]
                          if len(self.shapes[e]) > 1 else [surf.vec2pix((x, -y)) for x, y in self.shapes[e] * 2],
                          self.asphalt)
        for e in edges:  # junction areas (internal lanes are not drawn)
            pts = self.shapes[e]
            for x, y in (pts[0], pts[-1]):
                pg.draw.circle(surf, (78, 78, 84), surf.vec2pix((x, -y)), self.asphalt)
        if self.scale >= 1.0:  # markings are noise when a lane is a pixel wide
            for e in edges:
                for lane in self._lanes.get(e, ()):
                    self.lane_graphics.display(lane, surf)
        return surf

    def _tile(self, i: int, j: int):
        key = (i, j)
        if key not in self._tiles:
            if len(self._tiles) >= MAX_TILES:
                self._tiles.pop(next(iter(self._tiles)))
            self._tiles[key] = self._draw(i * TILE_PX, j * TILE_PX, (TILE_PX, TILE_PX))
        return self._tiles[key]

    def blit_onto(self, view, ox: int, oy: int) -> None:
        """Copy the layer window whose top-left is (ox, oy) [layer px] onto the view."""
        if not self.tiled:
            view.blit(self.whole, (-ox, -oy))
            return
        w, h = view.get_size()
        for j in range(max(0, oy // TILE_PX), (oy + h) // TILE_PX + 1):
            for i in range(max(0, ox // TILE_PX), (ox + w) // TILE_PX + 1):
                if i * TILE_PX <= self.size[0] and j * TILE_PX <= self.size[1]:
                    view.blit(self._tile(i, j), (i * TILE_PX - ox, j * TILE_PX - oy))


class HomeRenderer:
    """The household floor plan per step: rooms fill the picture on a grid chosen for the
    frame; in each room one row per piece of furniture (its state and what is on or in it), so
    no label covers another; the agent (magenta) beside what it stands at; the panel below."""

    def __init__(self, size=(800, 800), tasks: list[dict] | None = None):
        self.pg = _pygame()
        self.size = size
        self.panel = _Panel(self.pg, size, tasks)
        self.map_size = (size[0], size[1] - self.panel.height)
        self._fonts: dict[int, Any] = {}

    def _font(self, px: int):
        if px not in self._fonts:
            self._fonts[px] = ui_font(self.pg, px)
        return self._fonts[px]

    @staticmethod
    def grid(n: int, w: int, h: int) -> tuple[int, int]:
        """Columns and rows for n rooms in w x h: the largest smallest side of a cell."""
        best = (1, n)
        score = -1.0
        for cols in range(1, n + 1):
            rows = -(-n // cols)
            s = min(w / cols, h / rows) - 0.02 * (cols * rows - n) * min(w, h)
            if s > score:
                best, score = (cols, rows), s
        return best

    def frame(self, rec: dict[str, Any], layout: dict) -> np.ndarray:
        pg = self.pg
        view = pg.Surface(self.size)
        view.fill(BG)
        truth = rec.get(topics.TRUTH, {})
        state = truth.get("state", {})
        rooms = list(layout["rooms"])
        furn_in: dict[str, list[str]] = {r: [] for r in rooms}
        for f, r in sorted(layout["furniture_room"].items()):
            furn_in.setdefault(r, []).append(f)
        mw, mh = self.map_size
        cols, rows = self.grid(len(rooms), mw, mh)
        cw, ch = mw / cols, mh / rows
        lines = max(len(v) for v in furn_in.values()) + 1
        px = int(max(11, min(22, (ch - 10) / (lines + 2) - 1, cw / 12)))
        font, lh = self._font(px + 3), px + 1
        on: dict[str, list[str]] = {}
        for obj, (_rel, f) in sorted(state.get("place", {}).items()):
            on.setdefault(f, []).append(obj)
        status: dict[str, list[str]] = {}
        for table in ("power", "door"):
            for f, v in state.get(table, {}).items():
                status.setdefault(f, []).append(v)
        here, near = state.get("agent_room"), state.get("near")
        self.labels: list[tuple[str, tuple[int, int, int, int]]] = []  # (text, rect) drawn, for tests

        def put(surface, xy):
            view.blit(surface, xy)
            self.labels.append(("", (int(xy[0]), int(xy[1]), surface.get_width(), surface.get_height())))

        for i, r in enumerate(rooms):
            x, y = (i % cols) * cw, (i // cols) * ch
            rect = (int(x) + 2, int(y) + 2, int(cw) - 4, int(ch) - 4)
            pg.draw.rect(view, (92, 92, 128) if r == here else (62, 62, 78), rect)
            if r == here:
                pg.draw.rect(view, EGO, rect, 2)
            title = r + ("  (agent here)" if r == here and not near else "")
            put(font.render(_fit(font, title, rect[2] - 10), True, (240, 240, 240)), (rect[0] + 6, rect[1] + 4))
            yy = rect[1] + 4 + lh + 2
            furniture = furn_in.get(r, [])
            # rows left for objects on a row of their own, so that every piece of furniture shows
            spare = max(0, (rect[1] + rect[3] - yy) // lh - len(furniture))
            for f in furniture:
                if yy + lh > rect[1] + rect[3]:
                    break
                sq = max(6, px - 4)
                fx = rect[0] + 6 + sq + 6  # the agent marker goes left of it
                if f == near:
                    pg.draw.circle(view, EGO, (rect[0] + 6 + sq // 2, yy + lh // 2), sq // 2 + 1)
                pg.draw.rect(view, FURNITURE, (fx, yy + (lh - sq) // 2, sq, sq))
                text = f + (f" ({'/'.join(status[f])})" if f in status else "")
                label = font.render(_fit(font, text, rect[2] - (fx - rect[0]) - sq - 10), True, (232, 212, 170))
                put(label, (fx + sq + 5, yy))
                if f in on:  # what is on or in it: after the label, or on the next row
                    objs = ", ".join(on[f])
                    used = fx + sq + 5 + label.get_width()
                    right = rect[0] + rect[2] - 8
                    if font.size(": " + objs)[0] <= right - used:
                        put(font.render(": " + objs, True, OBJECTS), (used, yy))
                    elif spare == 0 and right - used > 30:  # no row to spare: as much as fits
                        put(font.render(_fit(font, ": " + objs, right - used), True, OBJECTS), (used, yy))
                    elif spare > 0:
                        spare -= 1
                        yy += lh
                        put(font.render(_fit(font, objs, right - fx - sq - 5), True, OBJECTS),
                            (fx + sq + 5, yy))
                yy += lh
        skill = rec.get(topics.SKILL, {}).get("skill", "")
        held = state.get("holding") or "nothing"
        steps = rec.get("steps")
        header = [f"t={rec.get('t')}{f'/{steps}' if steps else ''}   skill: {skill}   holds: {held}"]
        self.panel.draw(view, header, truth.get("conditions", []), legend=HOME_LEGEND)
        return np.transpose(pg.surfarray.array3d(view), (1, 0, 2)).copy()


def _fit(font, text: str, width: int) -> str:
    if font.size(text)[0] <= width:
        return text
    while text and font.size(text + "...")[0] > width:
        text = text[:-1]
    return text + "..."


def render_log(path: str | Path, out: str | Path, fps: float = 4.0, size=(800, 800), follow: str = "auto",
               start: float | None = None, end: float | None = None,
               max_frames: int | None = None) -> dict[str, Any]:
    """Render an episode log to a GIF or MP4. start/end in simulated seconds, start inclusive
    and end exclusive (as `logs cat`); at most max_frames frames. Returns figures (frames,
    seconds per frame)."""
    import time

    path, out = Path(path), Path(out)
    if not path.is_file():
        raise InputError(f"log {path} not found")
    if out.suffix.lower() not in (".gif", ".mp4"):
        raise InputError(f"-o must end in .gif or .mp4, got {out.name!r}")
    if follow not in ("auto", "ego", "none"):
        raise InputError(f"--follow must be auto, ego or none, got {follow!r}")
    steps = _Steps(path)
    ts = sorted(t for t, rec in steps.steps.items()
                if (start is None or rec["sim_s"] >= start) and (end is None or rec["sim_s"] < end))
    if max_frames is not None:
        ts = ts[:max_frames]
    if not ts:
        raise InputError(f"{path}: no steps to render in the chosen range")
    tasks = json.loads(steps.meta.get("tasks", "[]") or "[]")
    n_steps = int(steps.meta.get("steps", 0) or 0) or None
    if steps.env == "drive":
        net = steps.scenario.get("network") or str(Path(__file__).resolve().parents[2] / "networks" / "grid5x5")
        if not Path(net).is_dir():
            raise InputError(f"{path} names network {net}, which is not here; render needs its folder")
        renderer = DriveRenderer(net, size, follow, tasks)
        draw = lambda rec: renderer.frame(rec)  # noqa: E731
    else:
        layout = _home_layout(steps)
        renderer = HomeRenderer(size, tasks)
        draw = lambda rec: renderer.frame(rec, layout)  # noqa: E731
    t0 = time.perf_counter()
    frames = [draw({**steps.steps[t], "t": t, "steps": n_steps}) for t in ts]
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
    """Through a temporary file renamed over `out` (never through a link at that name; nothing
    half-written on a full disk); the folder is made if missing."""
    import imageio.v2 as imageio

    from exrap_drive.safeio import atomic_path, failed

    try:
        out.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise failed(out, exc) from exc
    with atomic_path(out, out.suffix.lower()) as tmp:
        if out.suffix.lower() == ".gif":
            imageio.mimsave(tmp, frames, format="GIF", duration=1000.0 / fps, loop=0)
        else:
            with imageio.get_writer(tmp, format="FFMPEG", fps=fps, codec="libx264", quality=7,
                                    macro_block_size=16) as w:
                for f in frames:
                    w.append_data(f)


def png_bytes(frame: np.ndarray) -> bytes:
    import imageio.v2 as imageio

    buf = io.BytesIO()
    imageio.imwrite(buf, frame, format="png")
    return buf.getvalue()
