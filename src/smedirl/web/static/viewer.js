// The replay page: lists the runs, draws one run at the timeline's time, plays it.
"use strict";

const viewer = { runs: [], current: null, index: 0, time: 0, playing: false, rewardShown: null };
window.viewer = viewer;

const canvas = document.getElementById("scene");
const ctx = canvas.getContext("2d");
const slider = document.getElementById("timeline");
const rewards = new Map();
let view = null;
let lastFrame = null;

function showError(text) { document.getElementById("error").textContent = text; }

function listRuns() {
  const box = document.getElementById("runs");
  const failuresOnly = document.getElementById("failures").checked;
  box.innerHTML = "";
  for (const r of viewer.runs) {
    if (failuresOnly && r.status === "success") continue;
    const div = document.createElement("div");
    div.dataset.index = r.index;
    div.dataset.status = r.status;
    div.className = viewer.current && viewer.current.index === r.index ? "current" : "";
    div.innerHTML = `<span class="${r.status === "success" ? "ok" : "fail"}">${r.status}</span> `;
    const crowd = r.humans > 1 ? ` (${r.humans} humans)` : "";
    div.appendChild(document.createTextNode(`${r.policy} ${r.episode} run ${r.run}${crowd}`));
    div.addEventListener("click", () => openRun(r.index));
    box.appendChild(div);
  }
}

async function openRun(index) {
  try {
    const run = await fetchJSON(`/api/run/${index}`);
    run.index = index;
    viewer.current = run;
    rewards.clear();
    view = makeView(canvas, run.scene);
    slider.max = run.time.length - 1;
    setIndex(0);
    document.getElementById("run-name").textContent = run.name;
    showLegend(document.getElementById("legend"), run.humans.length);
    showMetrics(run.metrics);
    listRuns();
    showError("");
  } catch (err) { showError(String(err)); }
}

function showMetrics(metrics) {
  const table = document.getElementById("metrics");
  table.innerHTML = "";
  for (const [k, v] of Object.entries(metrics)) {
    const tr = document.createElement("tr");
    const shown = metricText(v);
    tr.innerHTML = `<th></th><td></td>`;
    tr.children[0].textContent = k;
    tr.children[1].textContent = shown;
    table.appendChild(tr);
  }
}

// A metric as the table shows it: numbers to 3 decimals, yes / no, "-" for none (CSV gives text).
function metricText(v) {
  if (v === null || v === "") return "-";
  if (v === true || v === "True") return "yes";
  if (v === false || v === "False") return "no";
  const n = Number(v);
  if (Number.isNaN(n)) return String(v);
  return Number.isInteger(n) ? String(n) : n.toFixed(3);
}

function setIndex(i) {
  const run = viewer.current;
  viewer.index = Math.max(0, Math.min(run.time.length - 1, Math.round(i)));
  viewer.time = run.time[viewer.index];
  slider.value = viewer.index;
  document.getElementById("clock").textContent = `${viewer.time.toFixed(1)} s`;
  draw();
}

// The last replan at or before time t, or -1.
function replanAt(plans, t) {
  let k = -1;
  for (let j = 0; j < plans.time.length && plans.time[j] <= t + 1e-9; j++) k = j;
  return k;
}

function rewardImage(plans, k) {
  const key = `${viewer.current.index}/${k}`;
  if (rewards.has(key)) return rewards.get(key);
  rewards.set(key, null);
  fetchJSON(`/api/run/${viewer.current.index}/reward/${k}`).then((r) => {
    const { rows, cols } = plans.grid;
    const image = document.createElement("canvas");
    image.width = cols; image.height = rows;
    const c = image.getContext("2d");
    const data = c.createImageData(cols, rows);
    for (let i = 0; i < rows; i++) {
      for (let j = 0; j < cols; j++) {
        const [red, green, blue] = heat(r.values[i * cols + j] / 255);
        const o = ((rows - 1 - i) * cols + j) * 4;
        data.data[o] = red; data.data[o + 1] = green; data.data[o + 2] = blue; data.data[o + 3] = 210;
      }
    }
    c.putImageData(data, 0, 0);
    rewards.set(key, { image, x0: r.x0, y0: r.y0 });
    draw();
  }).catch((err) => showError(String(err)));
  return null;
}

function drawPlans(run) {
  viewer.rewardShown = null;
  if (!run.plans || !document.getElementById("show-reward").checked) return;
  const k = replanAt(run.plans, viewer.time);
  if (k < 0) return;
  const shown = rewardImage(run.plans, k);
  const g = run.plans.grid;
  if (shown) {
    const [px, py] = view.toPixel(shown.x0, shown.y0 + g.rows * g.resolution);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(shown.image, px, py, g.cols * g.resolution * view.scale, g.rows * g.resolution * view.scale);
    viewer.rewardShown = k;
  }
}

function draw() {
  const run = viewer.current;
  if (!run || !view) return;
  const i = viewer.index;
  drawFloor(ctx, view);
  drawPlans(run);
  drawObstacles(ctx, view);
  if (viewer.rewardShown !== null) drawPath(ctx, view, run.plans.path[viewer.rewardShown], "#fff", 3);
  run.human_goals.forEach((g, k) => drawGoal(ctx, view, g, HUMAN_COLORS[k]));
  drawGoal(ctx, view, run.robot_goal, ROBOT_COLOR);
  run.humans.forEach((path, k) => drawPath(ctx, view, path, HUMAN_COLORS[k], 1, [4, 3]));
  drawPath(ctx, view, run.robot, ROBOT_COLOR, 1, [4, 3]);
  run.humans.forEach((path, k) => drawPath(ctx, view, path.slice(0, i + 1), HUMAN_COLORS[k], 3));
  drawPath(ctx, view, run.robot.slice(0, i + 1), ROBOT_COLOR, 3);
  run.humans.forEach((path, k) => drawDisk(ctx, view, path[i], run.meta.radii.human, HUMAN_COLORS[k]));
  drawDisk(ctx, view, run.robot[i], run.meta.radii.robot, ROBOT_COLOR);
}

function play(now) {
  if (!viewer.playing || !viewer.current) { lastFrame = null; return; }
  const run = viewer.current;
  if (lastFrame !== null) {
    const t = viewer.time + (now - lastFrame) / 1000 * Number(document.getElementById("rate").value);
    let i = viewer.index;
    while (i + 1 < run.time.length && run.time[i + 1] <= t) i++;
    viewer.index = i;
    setIndex(i);
    viewer.time = Math.min(t, run.time[run.time.length - 1]);
    if (i === run.time.length - 1) togglePlay(false);
  }
  lastFrame = now;
  requestAnimationFrame(play);
}

function togglePlay(on) {
  viewer.playing = on;
  document.getElementById("play").textContent = on ? "Pause" : "Play";
  if (on) {
    if (viewer.current && viewer.index === viewer.current.time.length - 1) setIndex(0);
    lastFrame = null;
    requestAnimationFrame(play);
  }
}

document.getElementById("play").addEventListener("click", () => togglePlay(!viewer.playing));
slider.addEventListener("input", () => { togglePlay(false); setIndex(Number(slider.value)); });
document.getElementById("failures").addEventListener("change", listRuns);
document.getElementById("show-reward").addEventListener("change", draw);
window.addEventListener("keydown", (e) => {
  if (!viewer.current) return;
  if (e.code === "Space") { e.preventDefault(); togglePlay(!viewer.playing); }
  else if (e.code === "ArrowRight") setIndex(viewer.index + 1);
  else if (e.code === "ArrowLeft") setIndex(viewer.index - 1);
});

fetchJSON("/api/runs").then((doc) => {
  viewer.runs = doc.runs;
  document.getElementById("title").textContent = doc.title;
  listRuns();
  if (doc.runs.length) openRun(0);
}).catch((err) => showError(String(err)));
