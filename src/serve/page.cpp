// The one page `glint serve` serves: no files from disk, no external scripts.
#include "glint/serve/server.h"

namespace glint::serve {

namespace {

constexpr const char* kPage = R"HTML(<!doctype html>
<html><head><meta charset="utf-8"><title>glint serve</title>
<style>
body{font-family:sans-serif;margin:12px;background:#222;color:#ddd;display:flex;gap:16px}
#side{min-width:300px} pre{background:#300;color:#fcc;padding:6px;white-space:pre}
pre:empty{display:none} label{display:block;margin-top:6px;font-size:13px}
input[type=range]{width:220px} img{max-width:100%;max-height:94vh;border:1px solid #555}
</style></head><body>
<div><img id="image" alt="render"><pre id="diagnostics"></pre></div>
<div id="side">
<div id="status">waiting for the first render</div>
<div id="times" style="font-size:12px;color:#999"></div>
<div>image <span id="frame">0</span></div>
<label>display <select id="display"></select></label>
<label>view <select id="view"></select></label>
<div id="params"></div>
<label>as --set <input id="setargs" readonly size="34"></label>
<button id="copy">Copy as --set</button> <a id="save" href="/image.png" download="glint.png"><button>Save as image</button></a>
<label>pick a pixel (click the image); light <input id="light" size="10" placeholder="none"></label>
<pre id="pick" style="background:#113;color:#cdf"></pre>
<pre id="error"></pre>
</div>
<script>
"use strict";
const $ = id => document.getElementById(id);
let views = {}, pending = {}, busy = false, paramsKey = "";
function post(path, body) {
  return fetch(path, {method: "POST", body: new URLSearchParams(body)}).then(async r => {
    $("error").textContent = r.ok ? "" : await r.text();
    fetch("/set-arguments").then(r => r.text()).then(t => { $("setargs").value = t; });
  });
}
function flush() {
  const names = Object.keys(pending);
  if (busy || names.length == 0) return;
  const name = names[0], value = pending[name];
  delete pending[name];
  busy = true;
  post("/set", {name, value}).finally(() => { busy = false; flush(); });
}
function setParam(name, value) { pending[name] = value; flush(); }
function ms(v) { return v < 10 ? v.toFixed(1) : v.toFixed(0); }
function hex(v) { return Math.round(Math.min(1, Math.max(0, v)) * 255).toString(16).padStart(2, "0"); }
function control(p) {
  const label = document.createElement("label");
  label.textContent = p.name + " ";
  let input = document.createElement("input");
  input.id = p.name;
  const shown = document.createElement("span");
  shown.id = p.name + "-value";
  shown.textContent = p.value;
  if (p.kind == "choice") {
    input = document.createElement("select");
    input.id = p.name;
    p.choices.forEach(c => { const o = document.createElement("option"); o.textContent = c; o.selected = c == p.value; input.appendChild(o); });
    shown.textContent = "";
    input.addEventListener("change", () => setParam(p.name, input.value));
  } else if (p.kind == "number") {
    input.type = "range"; input.min = p.min; input.max = p.max; input.step = p.step;
    input.value = p.value;
    input.addEventListener("input", () => { shown.textContent = input.value; setParam(p.name, input.value); });
  } else if (p.kind == "vector" && p.value.slice(1, -1).trim().split(/\s+/).length == 3) {
    const c = p.value.slice(1, -1).trim().split(/\s+/).map(Number);
    input.type = "color"; input.value = "#" + c.map(hex).join("");
    input.addEventListener("input", () => {
      const v = [1, 3, 5].map(i => (parseInt(input.value.substr(i, 2), 16) / 255).toFixed(4));
      shown.textContent = "[" + v.join(" ") + "]"; setParam(p.name, shown.textContent);
    });
  } else {
    input.value = p.value;
    input.addEventListener("change", () => { shown.textContent = input.value; setParam(p.name, input.value); });
  }
  label.appendChild(input); label.appendChild(shown);
  return label;
}
function loadParams() {
  fetch("/params").then(r => r.json()).then(list => {
    const key = JSON.stringify(list.map(p => [p.name, p.kind]));
    if (key == paramsKey) return;
    paramsKey = key;
    const div = $("params"); div.textContent = "";
    list.forEach(p => div.appendChild(control(p)));
  });
}
function fill(select, names, current) {
  select.textContent = "";
  names.forEach(n => { const o = document.createElement("option"); o.textContent = n; o.selected = n == current; select.appendChild(o); });
}
fetch("/views").then(r => r.json()).then(j => {
  views = j.displays;
  fill($("display"), Object.keys(views), j.current[0]);
  fill($("view"), views[j.current[0]] || [], j.current[1]);
});
$("display").addEventListener("change", () => {
  fill($("view"), views[$("display").value], "");
  post("/view", {display: $("display").value, view: $("view").value});
});
$("view").addEventListener("change", () => post("/view", {display: $("display").value, view: $("view").value}));
$("copy").addEventListener("click", () => {
  $("setargs").select();
  if (navigator.clipboard) navigator.clipboard.writeText($("setargs").value).catch(() => {});
});
// The picked pixel, read again from each new image once the page is idle (not during a drag:
// a pick re-shades with the debug layers, which would delay the next frame).
let picked = null, repick = 0;
const kRepickIdleMs = 300;
function pick(x, y) {
  fetch("/pick?" + new URLSearchParams({x, y, light: $("light").value})).then(async r => {
    if (!r.ok) { $("pick").textContent = await r.text(); return; }
    const j = await r.json();
    $("pick").textContent = "pixel " + j.x + " " + j.y + " of image " + j.image + (j.light ? ", light " + j.light : "") + "\n" +
      (j.object === null ? "background (no object)" : "object " + j.object + ", material " + j.material + " (" + j.face + " face)") + "\n" +
      Object.entries(j.values).map(([k, v]) => k.padEnd(14) + v.toFixed(6)).join("\n");
  });
}
$("image").addEventListener("click", e => {
  const img = $("image");
  picked = {x: Math.floor(e.offsetX * img.naturalWidth / img.clientWidth),
            y: Math.floor(e.offsetY * img.naturalHeight / img.clientHeight)};
  pick(picked.x, picked.y);
});
const events = new EventSource("/events");
events.addEventListener("frame", e => {
  const f = JSON.parse(e.data);
  $("diagnostics").textContent = f.diagnostics;
  $("status").textContent = f.ok
    ? (f.mode == "reshade" ? "re-shaded" : "rendered") + " in " + ms(f.milliseconds) + " ms (" + f.why + ")"
    : "error, showing the last good image (" + ms(f.milliseconds) + " ms)";
  $("times").textContent = "load " + ms(f.times.load) + " \u00b7 shade " + ms(f.times.shade) +
    " \u00b7 colour " + ms(f.times.colour) + " \u00b7 PNG " + ms(f.times.write) + " ms (server side)";
  if (f.image_serial > 0) {
    $("image").src = "/image.png?v=" + f.image_serial;
    $("frame").textContent = f.image_serial;
    if (picked) {
      clearTimeout(repick);
      repick = setTimeout(() => pick(picked.x, picked.y), kRepickIdleMs);
    }
  }
  loadParams();
});
</script></body></html>
)HTML";

}  // namespace

const std::string& page_html() {
  static const std::string page = kPage;
  return page;
}

}  // namespace glint::serve
