#!/usr/bin/env python3
"""Where a vertex is in the GUI's window, and what the projects a window saved say, for
tests/gui/window_uses_test.sh. Vertices come from `candide export --format pts` (the engine's
own projection of a saved fit; 1-based, so pixel = file − 1).

  press PICTURE.png PTS VERTEX WIDTH HEIGHT   "X Y ZOOM": the whole screen pixel to press on
                                              VERTEX in a WIDTH×HEIGHT window, and the view's zoom
  dragged START.json START.pts SAVED.json SAVED.pts FRAME VERTEX DX DY ZOOM
                                              after a drag of DX, DY screen pixels: FRAME a key,
                                              VERTEX its one pin, moved toward the cursor, and the
                                              far face (beyond a third of the face width) within 1 px
  reached START.pts SAVED.pts VERTEX DX DY ZOOM
                                              VERTEX within 1 px of the cursor after that drag
  same A.json B.json FRAME [STATUS]           FRAME's fit, source and pins equal in both, and
                                              its status too (or B's is STATUS)
  status SAVED.json FRAME STATUS              FRAME's status is STATUS"""
import json
import math
import struct
import sys

# The frame view's place in the window: app/gui/gui_layout.h (the side panel, toolbar,
# timeline and status bar) under the menu bar, which is one ImGui frame height: the
# 15 px font and 4 px vertical frame padding of app/gui/gui_style.cpp.
SIDE_WIDTH, TOOLBAR_HEIGHT, TIMELINE_HEIGHT, STATUS_HEIGHT = 350, 38, 150, 26
MENU_HEIGHT = 15 + 2 * 4


def fail(why):
    sys.exit("FAIL: " + why)


def read_pts(path):
    numbers = open(path).read().split("{", 1)[1].split("}", 1)[0].split()
    v = [float(n) - 1.0 for n in numbers]
    return [(v[i], v[i + 1]) for i in range(0, len(v), 2)]


def png_size(path):
    header = open(path, "rb").read(24)
    if header[:8] != b"\x89PNG\r\n\x1a\n":
        fail(f"{path} is not a PNG")
    return struct.unpack(">II", header[16:24])


def view_transform(window_w, window_h, image_w, image_h):
    """app/gui/view_transform.cpp's fit_view at zoom 1 and no pan: (origin, offset, zoom)."""
    top = MENU_HEIGHT + TOOLBAR_HEIGHT
    view_w, view_h = window_w - SIDE_WIDTH, window_h - TIMELINE_HEIGHT - STATUS_HEIGHT - top
    zoom = min(view_w / image_w, view_h / image_h)
    offset = (int(0.5 * (view_w - image_w * zoom)), int(0.5 * (view_h - image_h * zoom)))
    return (0, top), offset, zoom


def press(picture, pts_path, vertex, window_w, window_h):
    points = read_pts(pts_path)
    (ox, oy), (dx, dy), zoom = view_transform(window_w, window_h, *png_size(picture))
    # ViewTransform::to_screen: image points at pixel centres, the screen in edge coordinates.
    screen = [(ox + dx + (x + 0.5) * zoom, oy + dy + (y + 0.5) * zoom) for x, y in points]
    # X has whole pixels only, so the press lands up to 0.7 px from the vertex; the drag keeps
    # that grab offset, so the vertex still follows the mouse's motion exactly.
    at = (round(screen[vertex][0]), round(screen[vertex][1]))
    mine = math.dist(screen[vertex], at)
    others = min(math.dist(s, at) for i, s in enumerate(screen) if i != vertex)
    if mine > 2 or others < mine + 4:
        fail(f"vertex {vertex} is {mine:.1f} px from its press point and another vertex {others:.1f} px: "
             "pick a vertex that stands apart")
    print(at[0], at[1], zoom)


def frame_of(project, frame):
    for f in project["frames"]:
        if f["frame"] == frame:
            return f
    fail(f"the project has no frame {frame}")


def pins_of(project, frame):
    pins = project.get("session", {}).get("pins", [])
    return sorted(v for p in pins if p["frame"] == frame for v in p["vertices"])


def cursor_after(points, vertex, dx, dy, zoom):
    """Where the cursor is in image pixels after a drag of (dx, dy) screen pixels that began on
    `vertex`: the drag keeps its grab offset, so it is the vertex moved by the mouse's motion."""
    return (points[vertex][0] + dx / zoom, points[vertex][1] + dy / zoom)


def dragged(start_json, start_pts, saved_json, saved_pts, frame, vertex, dx, dy, zoom):
    start, saved = json.load(open(start_json)), json.load(open(saved_json))
    a, b = read_pts(start_pts), read_pts(saved_pts)
    record = frame_of(saved, frame)
    if record["status"] != "key":
        fail(f"the dragged frame {frame} is '{record['status']}', not a key frame")
    if pins_of(saved, frame) != [vertex]:
        fail(f"frame {frame} pins {pins_of(saved, frame)}, not the dragged vertex {vertex} alone "
             f"(before: {pins_of(start, frame)}): the press did not take vertex {vertex}")
    cursor = cursor_after(a, vertex, dx, dy, zoom)
    width = max(x for x, _ in a) - min(x for x, _ in a)
    far = [i for i in range(len(a)) if math.dist(a[i], a[vertex]) > width / 3]
    far_move = max(math.dist(a[i], b[i]) for i in far)
    toward = math.dist(a[vertex], cursor) - math.dist(b[vertex], cursor)
    print(f"vertex {vertex}: cursor {math.dist(a[vertex], cursor):.2f} px away at the press, "
          f"{math.dist(b[vertex], cursor):.2f} px after the drag; {len(far)} far vertices moved ≤ {far_move:.2f} px")
    if far_move > 1.0:
        fail(f"a vertex farther than a third of the face width moved {far_move:.2f} px (more than 1)")
    if toward <= 0:
        fail(f"vertex {vertex} did not move toward the cursor")


def reached(start_pts, saved_pts, vertex, dx, dy, zoom):
    a, b = read_pts(start_pts), read_pts(saved_pts)
    cursor = cursor_after(a, vertex, dx, dy, zoom)
    miss = math.dist(b[vertex], cursor)
    print(f"vertex {vertex}: dragged {math.dist(a[vertex], cursor):.2f} px, ends {miss:.2f} px from the cursor")
    if miss > 1.0:
        fail(f"vertex {vertex} ends {miss:.2f} px from where the mouse let go of it (more than 1)")


def same(a_json, b_json, frame, status=None):
    a, b = json.load(open(a_json)), json.load(open(b_json))
    fa, fb = frame_of(a, frame), frame_of(b, frame)
    for key in ("fit", "source"):
        if fa[key] != fb[key]:
            fail(f"frame {frame}'s {key} is {fb[key]}, not {fa[key]} as before")
    if fb["status"] != (status or fa["status"]):
        fail(f"frame {frame} is '{fb['status']}', not '{status or fa['status']}'")
    if pins_of(a, frame) != pins_of(b, frame):
        fail(f"frame {frame} pins {pins_of(b, frame)}, not {pins_of(a, frame)} as before")


def status(saved_json, frame, want):
    got = frame_of(json.load(open(saved_json)), frame)["status"]
    if got != want:
        fail(f"frame {frame} is '{got}', not '{want}'")


if __name__ == "__main__":
    verb, args = (sys.argv[1], sys.argv[2:]) if len(sys.argv) > 1 else ("", [])
    if verb == "press" and len(args) == 5:
        press(args[0], args[1], int(args[2]), int(args[3]), int(args[4]))
    elif verb == "dragged" and len(args) == 9:
        dragged(*args[:4], int(args[4]), int(args[5]), float(args[6]), float(args[7]), float(args[8]))
    elif verb == "reached" and len(args) == 6:
        reached(args[0], args[1], int(args[2]), float(args[3]), float(args[4]), float(args[5]))
    elif verb == "same" and len(args) in (3, 4):
        same(args[0], args[1], int(args[2]), *args[3:])
    elif verb == "status" and len(args) == 3:
        status(args[0], int(args[1]), args[2])
    else:
        sys.exit(__doc__)
