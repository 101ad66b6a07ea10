// slamnav live view: a Foxglove WebSocket protocol client (foxglove.websocket.v1) that draws
// the bridge's channels on a canvas. Plain JavaScript, no build step, no outside files.
"use strict";

const SUBPROTOCOL = "foxglove.websocket.v1";
const OP_MESSAGE_DATA = 0x01;
const MESSAGE_DATA_HEADER = 13;  // opcode, uint32 subscription, uint64 time
const COMMAND_CHANNEL = 1;       // the page's own channel for NAVIGATION_COMMAND
const COMMAND = { STOP: 0, EXPLORE: 1, GO_TO: 2 };
const RECONNECT_MS = 1000;
const TRAIL_STEP_M = 0.05;
const TRAIL_MAX_POINTS = 20000;
const ROBOT_RADIUS_M = 0.3;
const COLORS = { unknown: "#a3a8ad", robot: "#1565c0", scan: "#e53935", path: "#1e88e5",
                 goal: "#43a047", trail: "#fb8c00", landmark: "#ff6f00", truth: "#6a1b9a",
                 frontier: "#00acc1" };

const canvas = document.getElementById("map");
const ctx = canvas.getContext("2d");
const decoder = new TextDecoder();
const encoder = new TextEncoder();

const state = {
  topics: new Map(),  // subscription id (= channel id) -> topic
  map: null,          // { image, originX, originY, width, height, resolution, known }
  scan: null, pose: null, truth: null, path: [], landmarks: [], frontiers: [], trail: [],
  services: new Map(), navigation: null, mapsDrawn: 0,
};
// The world point at the canvas centre and pixels per metre; `user` once panned or zoomed.
const view = { cx: 3, cy: 2, scale: 60, user: false };
let socket = null;
let drawPending = false;

// ---- protocol ----

function connect() {
  socket = new WebSocket(`ws://${location.host}/`, [SUBPROTOCOL]);
  socket.binaryType = "arraybuffer";
  socket.onopen = () => setConnected(true);
  socket.onclose = () => {
    setConnected(false);
    setTimeout(connect, RECONNECT_MS);
  };
  socket.onmessage = (event) => {
    if (typeof event.data === "string") onText(JSON.parse(event.data));
    else onMessageData(event.data);
  };
}

function onText(message) {
  if (message.op === "advertise") {
    const subscriptions = message.channels.map((c) => {
      state.topics.set(c.id, c.topic);
      return { id: c.id, channelId: c.id };
    });
    send({ op: "subscribe", subscriptions });
    send({ op: "advertise", channels: [{ id: COMMAND_CHANNEL, topic: "NAVIGATION_COMMAND",
                                         encoding: "json",
                                         schemaName: "slamnav.navigation_command_t" }] });
  } else if (message.op === "status") {
    setText("command-result", message.message);
  }
}

function onMessageData(buffer) {
  const data = new DataView(buffer);
  if (buffer.byteLength < MESSAGE_DATA_HEADER || data.getUint8(0) !== OP_MESSAGE_DATA) return;
  const topic = state.topics.get(data.getUint32(1, true));
  const handler = HANDLERS[topic];
  if (!handler) return;
  handler(JSON.parse(decoder.decode(new Uint8Array(buffer, MESSAGE_DATA_HEADER))));
  requestDraw();
}

function send(message) {
  if (socket && socket.readyState === WebSocket.OPEN) socket.send(JSON.stringify(message));
}

function sendCommand(command) {
  if (!socket || socket.readyState !== WebSocket.OPEN) {
    setText("command-result", "not connected: command not sent");
    return;
  }
  const payload = encoder.encode(JSON.stringify(command));
  const frame = new Uint8Array(5 + payload.length);
  frame[0] = OP_MESSAGE_DATA;
  new DataView(frame.buffer).setUint32(1, COMMAND_CHANNEL, true);
  frame.set(payload, 5);
  socket.send(frame);
  setText("command-result", "sent: " + JSON.stringify(command));
}

// ---- messages ----

function yawOf(q) { return 2 * Math.atan2(q.z, q.w); }
function poseOf(p) { return { x: p.position.x, y: p.position.y, theta: yawOf(p.orientation) }; }

function decodeGrid(grid) {
  const bytes = Uint8Array.from(atob(grid.data), (c) => c.charCodeAt(0));
  const width = grid.column_count;
  const height = Math.floor(bytes.length / grid.row_stride);
  const image = new ImageData(width, height);
  const known = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let row = 0; row < height; row++) {
    for (let col = 0; col < width; col++) {
      const value = bytes[row * grid.row_stride + col * grid.cell_stride];
      const at = ((height - 1 - row) * width + col) * 4;  // image rows run down, grid rows up
      const shade = value > 100 ? -1 : Math.round(255 - value * 2.55);
      if (shade >= 0) {
        known.minX = Math.min(known.minX, col); known.maxX = Math.max(known.maxX, col);
        known.minY = Math.min(known.minY, row); known.maxY = Math.max(known.maxY, row);
      }
      image.data[at] = image.data[at + 1] = image.data[at + 2] = shade >= 0 ? shade : 0;
      image.data[at + 3] = shade >= 0 ? 255 : 0;  // unknown: the background shows
    }
  }
  const bitmap = document.createElement("canvas");
  bitmap.width = width;
  bitmap.height = height;
  bitmap.getContext("2d").putImageData(image, 0, 0);
  const res = grid.cell_size.x;
  const origin = grid.pose.position;
  return { image: bitmap, originX: origin.x, originY: origin.y, width, height, resolution: res,
           known: { minX: origin.x + known.minX * res, maxX: origin.x + (known.maxX + 1) * res,
                    minY: origin.y + known.minY * res, maxY: origin.y + (known.maxY + 1) * res } };
}

function spheresOf(scene) {
  return scene.entities.flatMap((e) => e.spheres.map((s) => poseOf(s.pose)));
}

function addToTrail(pose) {
  const last = state.trail[state.trail.length - 1];
  if (last && Math.hypot(pose.x - last.x, pose.y - last.y) < TRAIL_STEP_M) return;
  state.trail.push({ x: pose.x, y: pose.y });
  if (state.trail.length > TRAIL_MAX_POINTS) state.trail.shift();
}

const HANDLERS = {
  MAP_VISUAL: (grid) => {
    state.map = decodeGrid(grid);
    if (!view.user) fitView();
  },
  LIDAR_SCAN: (scan) => { state.scan = scan; },
  POSE_ESTIMATE: (message) => {
    state.pose = poseOf(message.pose);
    addToTrail(state.pose);
    setText("pose", `x ${state.pose.x.toFixed(2)} m, y ${state.pose.y.toFixed(2)} m, ` +
                    `θ ${(state.pose.theta * 180 / Math.PI).toFixed(1)}°`);
  },
  GROUND_TRUTH: (message) => { state.truth = poseOf(message.pose); },
  PATH: (message) => { state.path = message.poses.map(poseOf); },
  LANDMARKS: (scene) => { state.landmarks = spheresOf(scene); },
  FRONTIERS: (scene) => { state.frontiers = spheresOf(scene); },
  SERVICE_STATUS: (status) => {
    state.services.set(status.name + "@" + status.host, status);
    renderServices();
  },
  NAVIGATION_STATUS: (status) => {
    state.navigation = status;
    setText("stage", status.stage_name);
    setText("stage-detail", status.detail);
  },
};

// ---- drawing ----

function toScreen(x, y) {
  return [canvas.clientWidth / 2 + (x - view.cx) * view.scale,
          canvas.clientHeight / 2 - (y - view.cy) * view.scale];
}

function toWorld(px, py) {
  return [view.cx + (px - canvas.clientWidth / 2) / view.scale,
          view.cy - (py - canvas.clientHeight / 2) / view.scale];
}

function fitView() {
  const k = state.map && state.map.known;
  if (!k || !isFinite(k.minX)) return;
  const margin = 0.5;
  view.cx = (k.minX + k.maxX) / 2;
  view.cy = (k.minY + k.maxY) / 2;
  view.scale = Math.min(canvas.clientWidth / (k.maxX - k.minX + 2 * margin),
                        canvas.clientHeight / (k.maxY - k.minY + 2 * margin));
}

function requestDraw() {
  if (drawPending) return;
  drawPending = true;
  requestAnimationFrame(draw);
}

function polyline(points, color, width) {
  if (points.length < 2) return;
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  points.forEach((p, i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, ...toScreen(p.x, p.y)));
  ctx.stroke();
}

function dot(x, y, radius, color) {
  ctx.fillStyle = color;
  ctx.beginPath();
  ctx.arc(...toScreen(x, y), radius, 0, 2 * Math.PI);
  ctx.fill();
}

function drawMap() {
  const m = state.map;
  if (!m) return;
  ctx.imageSmoothingEnabled = false;
  const [left, top] = toScreen(m.originX, m.originY + m.height * m.resolution);
  ctx.drawImage(m.image, left, top, m.width * m.resolution * view.scale,
                m.height * m.resolution * view.scale);
  state.mapsDrawn++;
}

function drawScan() {
  const scan = state.scan;
  const robot = state.pose;
  if (!scan || !robot || scan.ranges.length === 0) return;
  const mount = poseOf(scan.pose);
  const step = scan.ranges.length > 1 ? (scan.end_angle - scan.start_angle) / (scan.ranges.length - 1) : 0;
  ctx.fillStyle = COLORS.scan;
  scan.ranges.forEach((r, i) => {
    if (r === null) return;
    const a = scan.start_angle + i * step + mount.theta;
    const sx = mount.x + r * Math.cos(a);
    const sy = mount.y + r * Math.sin(a);
    const c = Math.cos(robot.theta), s = Math.sin(robot.theta);
    const [px, py] = toScreen(robot.x + c * sx - s * sy, robot.y + s * sx + c * sy);
    ctx.fillRect(px - 1.5, py - 1.5, 3, 3);
  });
}

function drawRobot(pose, color, filled) {
  const radius = Math.max(ROBOT_RADIUS_M * view.scale, 6);
  const [px, py] = toScreen(pose.x, pose.y);
  ctx.beginPath();
  ctx.arc(px, py, radius, 0, 2 * Math.PI);
  if (filled) {
    ctx.fillStyle = color;
    ctx.fill();
  }
  ctx.strokeStyle = filled ? "#fff" : color;
  ctx.lineWidth = 2;
  ctx.moveTo(px, py);
  ctx.lineTo(px + radius * Math.cos(pose.theta), py - radius * Math.sin(pose.theta));
  ctx.stroke();
}

function draw() {
  drawPending = false;
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== canvas.clientWidth * dpr || canvas.height !== canvas.clientHeight * dpr) {
    canvas.width = canvas.clientWidth * dpr;
    canvas.height = canvas.clientHeight * dpr;
  }
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = COLORS.unknown;
  ctx.fillRect(0, 0, canvas.clientWidth, canvas.clientHeight);
  drawMap();
  polyline(state.trail, COLORS.trail, 2);
  polyline(state.path, COLORS.path, 3);
  const goal = state.path[state.path.length - 1];
  if (goal) dot(goal.x, goal.y, 6, COLORS.goal);
  state.landmarks.forEach((l) => dot(l.x, l.y, 4, COLORS.landmark));
  state.frontiers.forEach((f) => dot(f.x, f.y, 5, COLORS.frontier));
  drawScan();
  if (state.truth) drawRobot(state.truth, COLORS.truth, false);
  if (state.pose) drawRobot(state.pose, COLORS.robot, true);
}

// ---- panel ----

function setText(id, text) { document.getElementById(id).textContent = text; }

function setConnected(connected) {
  const el = document.getElementById("connection");
  el.textContent = connected ? "connected to " + location.host : "disconnected (reconnecting)";
  el.className = connected ? "connected" : "disconnected";
}

function renderServices() {
  const body = document.querySelector("#services tbody");
  body.replaceChildren(...[...state.services.values()]
    .sort((a, b) => a.name.localeCompare(b.name))
    .map((s) => {
      const row = document.createElement("tr");
      row.className = s.state_name === "ok" ? "ok" : "bad";
      row.title = s.last_error || s.detail;
      for (const text of [s.name, s.state_name, s.cpu_pct.toFixed(1)]) {
        const cell = document.createElement("td");
        cell.textContent = text;
        row.appendChild(cell);
      }
      return row;
    }));
}

// ---- input ----

let drag = null;
canvas.addEventListener("mousedown", (e) => { drag = { x: e.offsetX, y: e.offsetY, moved: false }; });
canvas.addEventListener("mousemove", (e) => {
  if (!drag) return;
  const dx = e.offsetX - drag.x, dy = e.offsetY - drag.y;
  if (!drag.moved && Math.hypot(dx, dy) < 4) return;
  drag.moved = true;
  view.user = true;
  view.cx -= dx / view.scale;
  view.cy += dy / view.scale;
  drag.x = e.offsetX;
  drag.y = e.offsetY;
  requestDraw();
});
canvas.addEventListener("mouseup", (e) => {
  if (drag && !drag.moved) {
    const [x, y] = toWorld(e.offsetX, e.offsetY);
    sendCommand({ command: COMMAND.GO_TO, x: +x.toFixed(3), y: +y.toFixed(3) });
  }
  drag = null;
});
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  const [x, y] = toWorld(e.offsetX, e.offsetY);
  view.user = true;
  view.scale *= Math.exp(-e.deltaY * 0.001);
  const [nx, ny] = toWorld(e.offsetX, e.offsetY);  // keep the point under the cursor
  view.cx += x - nx;
  view.cy += y - ny;
  requestDraw();
}, { passive: false });
window.addEventListener("keydown", (e) => {
  if (e.key !== "f" && e.key !== "F") return;
  view.user = false;
  fitView();
  requestDraw();
});
window.addEventListener("resize", requestDraw);
document.getElementById("explore").onclick = () => sendCommand({ command: COMMAND.EXPLORE });
document.getElementById("stop").onclick = () => sendCommand({ command: COMMAND.STOP });

// What a test (or a curious user in the console) can read of the view.
window.slamnavView = {
  get mapsDrawn() { return state.mapsDrawn; },
  get pose() { return state.pose; },
  get connected() { return socket !== null && socket.readyState === WebSocket.OPEN; },
  worldToScreen: (x, y) => toScreen(x, y),
};

connect();
requestDraw();
