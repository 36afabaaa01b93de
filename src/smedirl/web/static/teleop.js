// The teleop page: draws the server's simulation and sends the person's commands.
"use strict";

const teleop = { state: null, errors: [], accepted: [], sent: 0 };
window.teleop = teleop;

const canvas = document.getElementById("scene");
const ctx = canvas.getContext("2d");
let view = null;
let trail = { robot: [], humans: [] };
let legendFor = 0;
let previous = null;
let received = 0;
let interval = 200;

const socket = new WebSocket(`ws://${location.host}/ws`);

// Send a message to the server; false when the socket is not open (yet, or any more).
function send(message) {
  if (socket.readyState !== WebSocket.OPEN) return false;
  socket.send(JSON.stringify(message));
  teleop.sent += 1;
  return true;
}

socket.onmessage = (event) => {
  const msg = JSON.parse(event.data);
  if (msg.type === "error") {
    teleop.errors.push(msg.message);
    document.getElementById("error").textContent = msg.message;
  } else if (msg.type === "accepted") {
    teleop.accepted.push(msg);
    const li = document.createElement("li");
    li.textContent = `accepted ${msg.episode} run ${msg.run} as ${msg.file}`;
    document.getElementById("log").prepend(li);
  } else if (msg.type === "state") {
    onState(msg);
  }
};
socket.onopen = () => { if (held.size) { const [x, y] = keyDirection(); send({ type: "drive", x, y }); } };
socket.onclose = () => { document.getElementById("error").textContent = "disconnected from the server"; };

function onState(s) {
  const old = teleop.state;
  if (s.trail) trail = s.trail;
  else if (!old || old.episode !== s.episode || old.run !== s.run || s.step < old.step) trail = { robot: [], humans: [] };
  if (s.robot && (!old || s.step !== old.step)) {
    trail.robot.push(s.robot);
    s.humans.forEach((p, k) => { (trail.humans[k] = trail.humans[k] || []).push(p); });
  }
  if (s.humans && s.humans.length !== legendFor) {
    legendFor = s.humans.length;
    showLegend(document.getElementById("legend"), legendFor);
  }
  const now = performance.now();
  if (old && s.step === old.step + 2) interval = Math.min(1000, now - received);
  previous = old && old.episode === s.episode && s.step >= old.step ? old : s;
  received = now;
  teleop.state = s;
  document.getElementById("progress").textContent = `${s.accepted} of ${s.total} accepted`;
  document.getElementById("episode").textContent = s.episode ? `${s.episode} (run ${s.run})` : "-";
  document.getElementById("time").textContent = s.time !== undefined ? `${s.time.toFixed(1)} s` : "-";
  document.getElementById("phase").textContent = s.phase;
  const status = document.getElementById("status");
  status.textContent = s.status || "";
  status.className = s.status === "success" ? "ok" : (s.status === "running" ? "" : "fail");
  if (s.phase !== "finished") document.getElementById("error").textContent = "";
}

// Keys: a direction from the held arrow / WASD keys, sent when it changes.
const DIRECTIONS = {
  ArrowUp: [0, 1], KeyW: [0, 1], ArrowDown: [0, -1], KeyS: [0, -1],
  ArrowLeft: [-1, 0], KeyA: [-1, 0], ArrowRight: [1, 0], KeyD: [1, 0],
};
const held = new Set();

function keyDirection() {
  let x = 0, y = 0;
  for (const code of held) { x += DIRECTIONS[code][0]; y += DIRECTIONS[code][1]; }
  const n = Math.hypot(x, y);
  return n > 0 ? [x / n, y / n] : [0, 0];
}

window.addEventListener("keydown", (e) => {
  if (e.code in DIRECTIONS) {
    e.preventDefault();
    if (!held.has(e.code)) { held.add(e.code); const [x, y] = keyDirection(); send({ type: "drive", x, y }); }
    document.getElementById("input").textContent = "keys";
  } else if (e.code === "Space") {
    e.preventDefault();
    send({ type: teleop.state && teleop.state.phase === "running" ? "pause" : "start" });
  } else if (e.code === "Enter") { e.preventDefault(); send({ type: "accept" }); }
  else if (e.code === "KeyR") send({ type: "redo" });
  else if (e.code === "KeyN") send({ type: "next" });
});
window.addEventListener("keyup", (e) => {
  if (e.code in DIRECTIONS && held.delete(e.code)) { const [x, y] = keyDirection(); send({ type: "drive", x, y }); }
});
window.addEventListener("blur", () => { if (held.size) { held.clear(); send({ type: "drive", x: 0, y: 0 }); } });

for (const id of ["start", "pause", "redo", "accept", "next"]) {
  document.getElementById(id).addEventListener("click", () => { send({ type: id }); canvas.focus(); });
}

canvas.addEventListener("click", (e) => {
  if (!view) return;
  const r = canvas.getBoundingClientRect();
  const [x, y] = view.toWorld((e.clientX - r.left) * canvas.width / r.width, (e.clientY - r.top) * canvas.height / r.height);
  send({ type: "waypoint", x, y });
  document.getElementById("input").textContent = "waypoints";
});

// Gamepad: the first pad's left stick, sent when it moves (a dead zone of 0.15).
let lastPad = [0, 0];
function pollGamepad() {
  const pads = navigator.getGamepads ? navigator.getGamepads() : [];
  const pad = Array.from(pads).find((p) => p);
  if (!pad) return;
  let [x, y] = [pad.axes[0] || 0, -(pad.axes[1] || 0)];
  if (Math.hypot(x, y) < 0.15) { x = 0; y = 0; }
  if (Math.abs(x - lastPad[0]) > 0.05 || Math.abs(y - lastPad[1]) > 0.05 || ((x || y) === 0 && (lastPad[0] || lastPad[1]))) {
    if (send({ type: "drive", x, y })) {
      lastPad = [x, y];
      document.getElementById("input").textContent = "gamepad";
    }
  }
  if (pad.buttons[0] && pad.buttons[0].pressed && teleop.state && teleop.state.phase === "ready") send({ type: "start" });
}

function lerp(a, b, t) { return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]; }

function draw() {
  pollGamepad();
  const s = teleop.state;
  if (view && s) {
    drawScene(ctx, view);
    if (s.robot) {
      s.human_goals.forEach((g, k) => drawGoal(ctx, view, g, HUMAN_COLORS[k]));
      drawGoal(ctx, view, s.robot_goal, ROBOT_COLOR);
      trail.humans.forEach((points, k) => drawPath(ctx, view, points, HUMAN_COLORS[k], 2, [4, 3]));
      drawPath(ctx, view, trail.robot, ROBOT_COLOR, 2, [4, 3]);
      drawPath(ctx, view, [s.robot, ...s.waypoints], "#000", 1, [2, 2]);
      const t = s.phase === "running" ? Math.min(1, (performance.now() - received) / interval) : 1;
      const p = previous && previous.robot ? previous : s;
      s.humans.forEach((h, k) => drawDisk(ctx, view, lerp(p.humans[k], h, t), view.scene.human_radius, HUMAN_COLORS[k]));
      drawDisk(ctx, view, lerp(p.robot, s.robot, t), view.scene.robot_radius, ROBOT_COLOR);
    }
  }
  requestAnimationFrame(draw);
}

fetchJSON("/api/scene").then((scene) => { view = makeView(canvas, scene); teleop.scene = scene; });
canvas.focus();
requestAnimationFrame(draw);
