// SPDX-License-Identifier: MIT
// Style, markup and script of the vac-view page. The script reads the data block
// (spec/viewing.md B.2), decodes shapes and frames once and draws a frame as SVG elements
// with the attributes renderSvg() writes, so a frame looks like `vac-slice` SVG.
#pragma once

namespace vacview {

inline constexpr const char* kPlayerStyle = R"CSS(html,body{margin:0;padding:0;background:#fff;font:13px sans-serif;color:#222}
#stage{position:relative;line-height:0;overflow:hidden}
#view{display:block}
#bar{display:flex;flex-wrap:wrap;align-items:center;gap:6px;padding:6px;background:#eee;border-top:1px solid #ccc}
#bar button{min-width:2.4em}
#scrub{flex:1 1 12em}
#time,#hover{font-variant-numeric:tabular-nums;white-space:pre}
#layers{padding:4px 6px;background:#f6f6f6}
#layers label{margin-right:1em}
)CSS";

inline constexpr const char* kPlayerBody = R"HTML(<div id="stage"><svg id="view" xmlns="http://www.w3.org/2000/svg"></svg></div>
<div id="bar"><button id="play" type="button" title="play / pause (space)">&#9654;</button><button id="prev" type="button" title="previous frame (left arrow)">&#9664;&#9646;</button><button id="next" type="button" title="next frame (right arrow)">&#9646;&#9654;</button><input id="scrub" type="range" min="0" value="0" step="1" aria-label="frame"><span id="time"></span><span id="hover"></span></div>
<div id="layers"></div>
)HTML";

inline constexpr const char* kPlayerScript = R"JS((function () {
'use strict';
var NS = 'http://www.w3.org/2000/svg';
var D = JSON.parse(document.getElementById('vac-data').textContent);
var TYPES = ['key-vertex', 'key-open-edge', 'key-closed-edge', 'key-face', 'inbetween-vertex',
             'inbetween-open-edge', 'inbetween-closed-edge', 'inbetween-face'];
function bytes(b64) {
  var s = atob(b64), a = new Uint8Array(s.length);
  for (var i = 0; i < s.length; i++) a[i] = s.charCodeAt(i);
  return a;
}
function Reader(a) { this.a = a; this.p = 0; }
Reader.prototype.u = function () {
  var r = 0, m = 1, b;
  do { b = this.a[this.p++]; r += (b & 127) * m; m *= 128; } while (b & 128);
  return r;
};
Reader.prototype.s = function () { var v = this.u(); return v % 2 ? -(v + 1) / 2 : v / 2; };
var q = D.scale;
function num(v) { return String(v / q); }
// Shapes: one record each (see the page format). The header of every record is read at
// once; its path only when the shape is first drawn.
var shapeBytes = bytes(D.shapes), shapes = [];
(function () {
  var r = new Reader(shapeBytes);
  for (var i = 0; i < D.shapeCount; i++) {
    var h = r.u(), s = {face: h & 1, evenodd: (h >> 1) & 1, layer: r.u(), cell: r.u(), type: r.u()};
    s.fill = 'rgb(' + r.u() + ',' + r.u() + ',' + r.u() + ')';
    s.alpha = r.u() / 1000;
    s.at = r.p;
    var nr = r.u();
    for (var k = 0; k < nr; k++) for (var n = 2 * r.u(); n > 0; n--) r.u();
    if (!s.face) for (var c = 3 * r.u(); c > 0; c--) r.u();
    shapes.push(s);
  }
})();
function geometry(s) {
  if (s.d !== undefined) return;
  var r = new Reader(shapeBytes);
  r.p = s.at;
  var x = 0, y = 0, d = [], nr = r.u();
  for (var k = 0; k < nr; k++) {
    var n = r.u();
    if (k) d.push(' ');
    for (var j = 0; j < n; j++) {
      x += r.s(); y += r.s();
      d.push((j ? ' L' : 'M') + num(x) + ',' + num(y));
    }
    d.push(' Z');
  }
  s.d = d.join('');
  s.caps = [];
  if (!s.face) {
    var nc = r.u();
    for (var c = 0; c < nc; c++) { x += r.s(); y += r.s(); s.caps.push([num(x), num(y), num(r.u())]); }
  }
}
var frames = [];
(function () {
  var r = new Reader(bytes(D.frames)), prev = [];
  for (var f = 0; f < D.times.length; f++) {
    var n = r.u(), cur = new Array(n);
    for (var k = 0; k < n; k++) cur[k] = (k < prev.length ? prev[k] : 0) + r.s();
    frames.push(cur);
    prev = cur;
  }
})();
var view = document.getElementById('view');
var box = D.box;
view.setAttribute('viewBox', box.join(' '));
view.setAttribute('width', box[2]);
view.setAttribute('height', box[3]);
function el(name, attrs) {
  var e = document.createElementNS(NS, name);
  for (var k in attrs) e.setAttribute(k, attrs[k]);
  return e;
}
function make(i) {
  var s = shapes[i], e;
  geometry(s);
  if (s.face) {
    e = el('path', {fill: s.fill, 'fill-opacity': s.alpha, 'fill-rule': s.evenodd ? 'evenodd' : 'nonzero', d: s.d});
  } else {
    e = el('g', {fill: s.fill});
    if (s.alpha < 1) e.setAttribute('opacity', s.alpha);
    if (s.d) e.appendChild(el('path', {'fill-rule': 'nonzero', d: s.d}));
    for (var c = 0; c < s.caps.length; c++) e.appendChild(el('circle', {cx: s.caps[c][0], cy: s.caps[c][1], r: s.caps[c][2]}));
  }
  e.setAttribute('data-shape', i);
  return e;
}
var layerOn = D.layers.map(function (l) { return l.visible; });
var groups = D.layers.map(function (l, i) {
  var g = el('g', {'data-layer': i});
  view.appendChild(g);
  return g;
});
var cache = {}, current = -1;
function draw(i) {
  var next = {};
  groups.forEach(function (g, li) {
    g.textContent = '';
    g.style.display = layerOn[li] ? '' : 'none';
    var l = D.layers[li];
    if (l.background) g.appendChild(el('rect', {x: box[0], y: box[1], width: box[2], height: box[3],
                                                fill: l.background, 'fill-opacity': l.backgroundOpacity}));
  });
  var list = frames[i] || [];
  for (var k = 0; k < list.length; k++) {
    var id = list[k], e = cache[id];
    if (!e || e.parentNode) e = make(id);  // a node already placed in this frame is copied
    next[id] = e;
    var g = groups[shapes[id].layer];
    if (g) g.appendChild(e);
  }
  cache = next;
  current = i;
  scrub.value = i;
  var t = D.times[i];
  timeOut.textContent = 't = ' + (t === undefined ? '-' : +t.toFixed(4)) + '   frame ' + (i + 1) + '/' + D.times.length;
  document.body.setAttribute('data-frame', i);
  document.body.setAttribute('data-time', t === undefined ? '' : t);
}
var scrub = document.getElementById('scrub'), timeOut = document.getElementById('time');
var hover = document.getElementById('hover'), playButton = document.getElementById('play');
scrub.max = Math.max(0, D.times.length - 1);
var playing = false, direction = 1, last = 0, acc = 0;
function setPlaying(p) {
  playing = p && D.times.length > 1;
  playButton.innerHTML = playing ? '&#10074;&#10074;' : '&#9654;';
  document.body.setAttribute('data-playing', playing ? '1' : '0');
  if (playing) { last = performance.now(); acc = 0; requestAnimationFrame(tick); }
}
function advance() {
  var n = D.times.length, i = current + direction;
  if (i >= n || i < 0) {
    if (D.mode === 'loop') i = direction > 0 ? 0 : n - 1;
    else if (D.mode === 'bounce') { direction = -direction; i = current + direction; }
    else { setPlaying(false); return; }
  }
  draw(Math.max(0, Math.min(n - 1, i)));
}
function tick(now) {
  if (!playing) return;
  acc += (now - last) / 1000;
  last = now;
  var step = 1 / D.fps, steps = 0;
  while (acc >= step && playing && steps < 8) { acc -= step; advance(); steps++; }
  if (acc > step) acc = 0;
  if (playing) requestAnimationFrame(tick);
}
function seek(i) {
  if (!D.times.length) return;
  draw(Math.max(0, Math.min(D.times.length - 1, i)));
}
function seekTime(t) {
  var best = 0;
  for (var i = 0; i < D.times.length; i++) if (Math.abs(D.times[i] - t) < Math.abs(D.times[best] - t)) best = i;
  seek(best);
}
playButton.onclick = function () {
  if (!playing && D.mode === 'once' && current === D.times.length - 1) seek(0);
  setPlaying(!playing);
};
document.getElementById('prev').onclick = function () { setPlaying(false); seek(current - 1); };
document.getElementById('next').onclick = function () { setPlaying(false); seek(current + 1); };
scrub.oninput = function () { setPlaying(false); seek(+scrub.value); };
document.addEventListener('keydown', function (e) {
  if (e.target && e.target.tagName === 'INPUT' && e.target.type !== 'range' && e.target.type !== 'checkbox') return;
  var k = e.key;
  if (k === ' ' || k === 'Spacebar') playButton.onclick();
  else if (k === 'ArrowRight' || k === 'ArrowUp') { setPlaying(false); seek(current + 1); }
  else if (k === 'ArrowLeft' || k === 'ArrowDown') { setPlaying(false); seek(current - 1); }
  else if (k === 'Home') { setPlaying(false); seek(0); }
  else if (k === 'End') { setPlaying(false); seek(D.times.length - 1); }
  else return;
  e.preventDefault();
});
view.addEventListener('mousemove', function (e) {
  var t = e.target;
  while (t && t !== view && !t.hasAttribute('data-shape')) t = t.parentNode;
  if (!t || t === view) { hover.textContent = ''; return; }
  var s = shapes[+t.getAttribute('data-shape')];
  hover.textContent = 'cell ' + s.cell + ' (' + (TYPES[s.type] || '?') + ', ' + D.layers[s.layer].name + ')';
});
view.addEventListener('mouseleave', function () { hover.textContent = ''; });
var layersDiv = document.getElementById('layers');
D.layers.forEach(function (l, i) {
  var label = document.createElement('label'), box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = layerOn[i];
  box.setAttribute('data-layer', i);
  box.onchange = function () { layerOn[i] = box.checked; groups[i].style.display = box.checked ? '' : 'none'; };
  label.appendChild(box);
  label.appendChild(document.createTextNode(' ' + l.name));
  layersDiv.appendChild(label);
});
function fromHash() {
  var m = /(?:^#|&)t=([-+0-9.eE]+)/.exec(location.hash);
  if (m) { setPlaying(false); seekTime(parseFloat(m[1])); return true; }
  return false;
}
window.addEventListener('hashchange', fromHash);
window.vacPlayer = {
  frameCount: D.times.length, times: D.times, seek: seek, seekTime: seekTime,
  frame: function () { return current; }, time: function () { return D.times[current]; },
  play: function () { setPlaying(true); }, pause: function () { setPlaying(false); },
  playing: function () { return playing; }
};
if (!fromHash()) seek(0);
document.body.setAttribute('data-ready', '1');
})();
)JS";

}  // namespace vacview
