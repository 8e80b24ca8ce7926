#!/usr/bin/env python3
"""What a person sees on, and does to, an X display, for tests/gui/window_uses_test.sh. Only
the standard library and libX11 (which the GUI itself loads), through ctypes.

  x11_probe.py shot FILE             the root window's pixels as a binary PPM
  x11_probe.py buttons FILE          the button faces in a PPM (a modal prompt dims those
                                     behind it): "x y w h" per line
  x11_probe.py prompt BEFORE NOW     the centres "x y" of the buttons of a prompt that opened
                                     between PPMs BEFORE and NOW, left to right; exit status 1
                                     when none did
  x11_probe.py menu-bottom A B X0 X1 the lowest row that differs between PPMs A and B in
                                     columns [X0, X1): the bottom edge of a menu opened between
  x11_probe.py close WINDOW          the close request a window manager sends when a person
                                     clicks a window's close button (WM_DELETE_WINDOW)

The display is $DISPLAY. Pixels are read from the X server, never from the program's own
output, so they are what was on the screen."""
import ctypes
import sys

# Dear ImGui's button face in the studio's style (gui_style.cpp: ImGuiCol_Button 0.22, 0.24,
# 0.28, opaque), as 8-bit RGB: exactly this colour wherever a button is drawn and not hovered.
BUTTON_FACE = (56, 61, 71)
# A run of face pixels this long on a row is a button, not a stray pixel of a picture.
MIN_FACE_RUN = 12
TEXT_ROWS = 16  # a line of the studio's 15 px font


def open_display(x11):
    x11.XOpenDisplay.restype = ctypes.c_void_p
    display = x11.XOpenDisplay(None)
    if not display:
        sys.exit("cannot open the X display named by DISPLAY")
    return display


class XImage(ctypes.Structure):
    # The leading fields of Xlib's XImage, up to the ones read here.
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                ("format", ctypes.c_int), ("data", ctypes.c_void_p), ("byte_order", ctypes.c_int),
                ("bitmap_unit", ctypes.c_int), ("bitmap_bit_order", ctypes.c_int),
                ("bitmap_pad", ctypes.c_int), ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int),
                ("bits_per_pixel", ctypes.c_int)]


def shot(path):
    x11 = ctypes.CDLL("libX11.so.6")
    display = open_display(x11)
    x11.XDefaultRootWindow.restype = ctypes.c_ulong
    x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
    root = x11.XDefaultRootWindow(display)
    x11.XDefaultScreen.argtypes = [ctypes.c_void_p]
    screen = x11.XDefaultScreen(display)
    for name in ("XDisplayWidth", "XDisplayHeight"):
        getattr(x11, name).argtypes = [ctypes.c_void_p, ctypes.c_int]
    w, h = x11.XDisplayWidth(display, screen), x11.XDisplayHeight(display, screen)
    x11.XGetImage.restype = ctypes.POINTER(XImage)
    x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int, ctypes.c_uint,
                              ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    all_planes, z_pixmap = (1 << 64) - 1, 2
    image = x11.XGetImage(display, root, 0, 0, w, h, all_planes, z_pixmap).contents
    if image.bits_per_pixel != 32:
        sys.exit(f"the screen has {image.bits_per_pixel} bits a pixel; start Xvfb with a 24-bit screen")
    raw = ctypes.string_at(image.data, image.bytes_per_line * h)
    rgb = bytearray(w * h * 3)
    for y in range(h):
        row = raw[y * image.bytes_per_line:y * image.bytes_per_line + 4 * w]
        # 24-bit TrueColor on a little-endian server: B, G, R, pad.
        rgb[y * w * 3 + 0:(y + 1) * w * 3:3] = row[2::4]
        rgb[y * w * 3 + 1:(y + 1) * w * 3:3] = row[1::4]
        rgb[y * w * 3 + 2:(y + 1) * w * 3:3] = row[0::4]
    with open(path, "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (w, h) + bytes(rgb))


def read_ppm(path):
    data = open(path, "rb").read()
    magic, w, h, depth, pixels = data.split(maxsplit=4)
    if magic != b"P6" or depth != b"255":
        sys.exit(f"{path} is not a binary 8-bit PPM")
    return int(w), int(h), pixels


def button_faces(path):
    """Rectangles [x0, x1, y0, y1] of rows that hold a long run of the button face, merged
    down the screen."""
    w, h, px = read_ppm(path)
    face = bytes(BUTTON_FACE)
    found = []  # [x0, x1, y0, y1]
    for y in range(h):
        row = px[y * w * 3:(y + 1) * w * 3]
        x = 0
        while x < w:
            at = row.find(face, 3 * x)
            if at < 0:
                break
            if at % 3:  # the colour's bytes straddling two pixels
                x = at // 3 + 1
                continue
            x = start = at // 3
            while x < w and row[3 * x:3 * x + 3] == face:
                x += 1
            if x - start < MIN_FACE_RUN:
                continue
            # A label splits the face's rows into short runs, or none long enough: a run below
            # a face, within a line of text, that overlaps it belongs to it.
            for r in found:
                if r[3] >= y - TEXT_ROWS and start < r[1] + 2 and x > r[0] - 2:
                    r[0], r[1], r[3] = min(r[0], start), max(r[1], x), y
                    break
            else:
                found.append([start, x, y, y])
    return found


def prompt(before_path, now_path):
    """A prompt opened when button faces that were not there before form one row, side by side."""
    before = button_faces(before_path)
    faces = sorted(f for f in button_faces(now_path) if f not in before)
    one_row = len(faces) >= 2 and all(f[2:] == faces[0][2:] for f in faces)
    side_by_side = all(b[0] - a[1] < 40 for a, b in zip(faces, faces[1:]))
    if not (one_row and side_by_side):
        sys.exit(1)
    for x0, x1, y0, y1 in faces:
        print((x0 + x1) // 2, (y0 + y1) // 2)


def menu_bottom(a_path, b_path, x0, x1):
    w, h, a = read_ppm(a_path)
    w2, h2, b = read_ppm(b_path)
    if (w, h) != (w2, h2):
        sys.exit("the two screenshots differ in size")
    for y in range(h - 1, -1, -1):
        if a[(y * w + x0) * 3:(y * w + x1) * 3] != b[(y * w + x0) * 3:(y * w + x1) * 3]:
            print(y)
            return
    sys.exit("the two screenshots do not differ there")


class XClientMessageEvent(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong), ("send_event", ctypes.c_int),
                ("display", ctypes.c_void_p), ("window", ctypes.c_ulong), ("message_type", ctypes.c_ulong),
                ("format", ctypes.c_int), ("l", ctypes.c_long * 5)]


class XEvent(ctypes.Union):
    _fields_ = [("xclient", XClientMessageEvent), ("pad", ctypes.c_long * 24)]


def close(window):
    x11 = ctypes.CDLL("libX11.so.6")
    display = open_display(x11)
    x11.XInternAtom.restype = ctypes.c_ulong
    x11.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    protocols = x11.XInternAtom(display, b"WM_PROTOCOLS", 0)
    delete = x11.XInternAtom(display, b"WM_DELETE_WINDOW", 0)
    event = XEvent()
    client_message = 33
    event.xclient.type = client_message
    event.xclient.window = window
    event.xclient.message_type = protocols
    event.xclient.format = 32
    event.xclient.l[0] = delete
    event.xclient.l[1] = 0  # CurrentTime
    x11.XSendEvent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long, ctypes.POINTER(XEvent)]
    if not x11.XSendEvent(display, window, 0, 0, ctypes.byref(event)):
        sys.exit("XSendEvent refused the close request")
    x11.XFlush.argtypes = [ctypes.c_void_p]
    x11.XFlush(display)


if __name__ == "__main__":
    verb, args = (sys.argv[1], sys.argv[2:]) if len(sys.argv) > 1 else ("", [])
    if verb == "shot" and len(args) == 1:
        shot(args[0])
    elif verb == "buttons" and len(args) == 1:
        for x0, x1, y0, y1 in button_faces(args[0]):
            print(x0, y0, x1 - x0, y1 - y0 + 1)
    elif verb == "prompt" and len(args) == 2:
        prompt(args[0], args[1])
    elif verb == "menu-bottom" and len(args) == 4:
        menu_bottom(args[0], args[1], int(args[2]), int(args[3]))
    elif verb == "close" and len(args) == 1:
        close(int(args[0], 0))
    else:
        sys.exit(__doc__)
