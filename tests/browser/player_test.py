# SPDX-License-Identifier: MIT
"""Browser test of vac-view, the HTML report of vac-validate and the animated SVG of
vac-convert, in headless Chromium with the network off:
  - no console errors or exceptions on any page;
  - at several frames the player's picture equals the static `vac-slice` SVG of that time
    rendered by Chromium at the same size (at most 1 % of pixels differ), and so does the
    animated SVG paused at that frame;
  - the controls work: keys, buttons, the scrub bar, play/pause, layer toggles, the cell
    under the pointer;
  - the report shows pictures, and a picture opens the player at the issue's time.
usage: player_test.py --tools BUILD/tools --work DIR --conformance DIR [--torus FILE]
Exits 77 (skipped) without Chromium."""
import argparse
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402

MAX_DIFFERING = 0.01
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    r = subprocess.run(list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if r.returncode not in (0, 1):
        raise RuntimeError("%s failed (%d): %s" % (" ".join(args), r.returncode, r.stderr))
    return r


def url(path, fragment=""):
    return "file://" + os.path.abspath(path) + fragment


def picture_box(b):
    r = b.eval("JSON.stringify(document.getElementById('view').getBoundingClientRect())")
    r = json.loads(r)
    return r["x"], r["y"], r["width"], r["height"]


def compare_frames(b, tools, name, doc, work, picks):
    """Player and animated SVG against the static SVG at the frames `picks` (indices)."""
    html = os.path.join(work, name + ".html")
    svg = os.path.join(work, name + ".anim.svg")
    stats = run(os.path.join(tools, "vac-view"), doc, "-o", html, "--stats").stdout.strip()
    run(os.path.join(tools, "vac-convert"), "--no-validate", doc, svg)
    print("  " + stats.replace("\n", "\n  "))
    seconds = b.navigate(url(html))
    ready = b.eval("document.body.getAttribute('data-ready')")
    print("  %s: page %d bytes, loaded in %.3f s" % (name, os.path.getsize(html), seconds))
    check(ready == "1", name + ": player ready after load")
    times = b.eval("vacPlayer.times")
    x, y, w, h = picture_box(b)
    fps = None
    for k in picks:
        k = min(k, len(times) - 1)
        t = times[k]
        b.eval("vacPlayer.seek(%d)" % k)
        shown = b.eval("vacPlayer.frame()")
        player = b.screenshot(x, y, w, h)
        static = os.path.join(work, "%s-%g.svg" % (name, t))
        run(os.path.join(tools, "vac-slice"), "--no-validate", doc, "--time", repr(t), "-o", static)
        b.navigate(url(static))
        reference = b.screenshot(0, 0, w, h)
        d = cdp.differing_fraction(player, reference)
        check(shown == k and d <= MAX_DIFFERING,
              "%s: player frame %d (t=%g) vs vac-slice SVG: %.4f %% of %dx%d pixels differ"
              % (name, k, t, 100 * d, w, h))
        b.navigate(url(svg))
        if fps is None:
            fps = float(json.loads(open(html, encoding="utf-8").read().split('"fps":', 1)[1].split(",", 1)[0]))
        b.eval("document.documentElement.pauseAnimations(); document.documentElement.setCurrentTime(%r); true"
               % ((k + 0.5) / fps))
        time.sleep(0.05)
        animated = b.screenshot(0, 0, w, h)
        d = cdp.differing_fraction(animated, reference)
        check(d <= MAX_DIFFERING, "%s: animated SVG at frame %d (t=%g) vs vac-slice SVG: %.4f %% differ"
              % (name, k, t, 100 * d))
        b.navigate(url(html))
    return html


def controls(b, html):
    b.navigate(url(html))
    n = b.eval("vacPlayer.frameCount")
    frame = lambda: b.eval("vacPlayer.frame()")  # noqa: E731
    check(frame() == 0, "controls: opens at the first frame")
    b.key("ArrowRight", keycode=39)
    b.key("ArrowRight", keycode=39)
    check(frame() == 2, "controls: right arrow steps forward")
    b.key("ArrowLeft", keycode=37)
    check(frame() == 1, "controls: left arrow steps back")
    b.key("End", keycode=35)
    check(frame() == n - 1, "controls: End goes to the last frame")
    b.key("Home", keycode=36)
    check(frame() == 0, "controls: Home goes to the first frame")

    def centre(element_id):
        r = json.loads(b.eval("JSON.stringify(document.getElementById('%s').getBoundingClientRect())" % element_id))
        return r["x"] + r["width"] / 2, r["y"] + r["height"] / 2, r

    b.click(*centre("next")[:2])
    check(frame() == 1, "controls: the next button steps forward")
    b.click(*centre("prev")[:2])
    check(frame() == 0, "controls: the previous button steps back")
    _, cy, r = centre("scrub")
    b.click(r["x"] + r["width"] * 0.75, cy)
    f = frame()
    check(abs(f - 0.75 * (n - 1)) <= max(2, n * 0.05), "controls: clicking the scrub bar at 3/4 shows frame %d of %d" % (f, n))
    text = b.eval("document.getElementById('time').textContent")
    t = b.eval("vacPlayer.time()")
    check(("t = %g" % t) in text or ("t = " + str(t)) in text, "controls: the time readout says %r" % text)
    b.key("Home", keycode=36)
    b.key(" ", code="Space", keycode=32)
    check(b.eval("vacPlayer.playing()") is True, "controls: space starts playing")
    time.sleep(0.6)
    b.key(" ", code="Space", keycode=32)
    played = frame()
    check(b.eval("vacPlayer.playing()") is False and played > 0, "controls: space pauses, after playing to frame %d" % played)
    b.key("Home", keycode=36)
    b.click(*centre("play")[:2])
    check(b.eval("vacPlayer.playing()") is True, "controls: the play button plays")
    time.sleep(0.4)
    b.click(*centre("play")[:2])
    check(b.eval("vacPlayer.playing()") is False and frame() > 0,
          "controls: the play button pauses (at frame %d)" % frame())
    # The cell under the pointer: a point of the picture over some cell.
    spot = b.eval("""(function () {
      var r = document.getElementById('view').getBoundingClientRect();
      for (var y = r.top + 2; y < r.bottom; y += 7)
        for (var x = r.left + 2; x < r.right; x += 7) {
          var e = document.elementFromPoint(x, y);
          while (e && e.getAttribute && !e.hasAttribute('data-shape')) e = e.parentNode;
          if (e && e.getAttribute) return [x, y, e.getAttribute('data-shape')];
        }
      return null; })()""")
    check(spot is not None, "controls: some cell is drawn under a point of the picture")
    if spot:
        b.send("Input.dispatchMouseEvent", type="mouseMoved", x=spot[0], y=spot[1])
        hover = b.eval("document.getElementById('hover').textContent")
        check(hover.startswith("cell ") and "(" in hover, "controls: the pointer names the cell: %r" % hover)
    box = json.loads(b.eval("JSON.stringify(document.querySelector('#layers input').getBoundingClientRect())"))
    b.click(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    hidden = b.eval("document.querySelector('#view g[data-layer=\"0\"]').style.display")
    check(hidden == "none", "controls: the layer toggle hides the layer")


def report(b, tools, conformance, work):
    files = [os.path.join(conformance, "invalid", "EDGE_END_OFF_VERTEX", "first-sample-off.vac"),
             os.path.join(conformance, "invalid", "SPATIAL_DISCONTINUITY", "vertices-swapped.vac"),
             os.path.join(conformance, "valid", "key-cells.vac")]
    out = os.path.join(work, "report.html")
    r = run(os.path.join(tools, "vac-validate"), "--format", "html", "-o", out, *files)
    check(r.returncode == 1, "report: vac-validate --format html exits 1 for invalid files")
    seconds = b.navigate(url(out))
    print("  report: page %d bytes, loaded in %.3f s" % (os.path.getsize(out), seconds))
    pictures = b.eval("document.querySelectorAll('td.pic svg').length")
    marked = b.eval("document.querySelectorAll('td.pic svg [stroke=\"rgb(220,0,0)\"]').length")
    check(pictures >= 2 and marked >= 1, "report: %d pictures, %d highlighted cells" % (pictures, marked))
    link = b.eval("(function(){var a=document.querySelector('td.pic a');return a?a.getAttribute('href'):null;})()")
    check(link is not None and "#t=" in link, "report: a picture links to the player at a time: %r" % link)
    if link:
        t = float(link.split("#t=")[1])
        b.navigate(url(os.path.join(work, link.split("#")[0]), "#t=" + link.split("#t=")[1]))
        shown = b.eval("vacPlayer.time()")
        times = b.eval("vacPlayer.times")
        nearest = min(times, key=lambda x: abs(x - t)) if times else None
        check(shown == nearest, "report: the link opens the player at t=%s (shows %s)" % (t, shown))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tools", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--conformance", required=True)
    ap.add_argument("--torus")
    a = ap.parse_args()
    chromium = cdp.find_chromium()
    if not chromium:
        print("chromium not found: skipped")
        return cdp.SKIP
    os.makedirs(a.work, exist_ok=True)
    gen = os.path.join(a.work, "gen.vac")
    run(os.path.join(a.tools, "vac-gen"), "--strokes", "16", "--faces", "4", "--keys", "3", "--seed", "7", "-o", gen)
    started = time.time()
    b = cdp.Browser(chromium, width=2000, height=1300)
    try:
        html = compare_frames(b, a.tools, "gen", gen, a.work, [0, 7, 15, 10 ** 6])
        if a.torus and os.path.exists(a.torus):
            compare_frames(b, a.tools, "torus", a.torus, a.work, [0, 5, 17, 30, 10 ** 6])
        else:
            print("torus not given: its frames not compared")
        controls(b, html)
        report(b, a.tools, a.conformance, a.work)
        check(not b.errors, "no console errors or exceptions" + ("".join("\n  " + e for e in b.errors)))
    finally:
        b.close()
    print("%d failures, %.1f s" % (len(failures), time.time() - started))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
