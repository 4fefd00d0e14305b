// view.html: the 3D replay of one plan. Everything it shows comes from the JSON sextic embeds
// (see apps/sextic/view_page.cpp); nothing is recomputed here except drawing.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { readData, injectStyles, fmt, el, table, palette, plot, uPlot } from './common.js';

const D = readData();
injectStyles();

const n = D.times.length;
const dof = D.q.length;
const links = D.links.length;
const pointCount = D.poses[0].length / 3;
const duration = D.times[n - 1];
const S = D.summary;
const obstacleTypes = D.scenario.obstacles.map((o) => o.type);

// Colours. Links go from red (in contact) through orange to green (clear by `clearScale` mm or more).
const colors = { obstacle: '#3d6fd6', superquadric: '#e8b400', path: '#6b7785', pathCollision: '#d62728', closest: '#111111',
  contact: '#d62728', warn: '#ff9f1c', clear: '#2ca02c', background: '#ffffff' };
const clearScale = 50; // mm
const contactColor = new THREE.Color(colors.contact), warnColor = new THREE.Color(colors.warn), clearColor = new THREE.Color(colors.clear);
function clearanceColor(c, out) {
  if (c === null || c === undefined) return out.copy(clearColor);
  if (c <= 0) return out.copy(contactColor);
  const x = Math.min(1, c / clearScale);
  return x < 0.5 ? out.copy(contactColor).lerp(warnColor, x * 2) : out.copy(warnColor).lerp(clearColor, (x - 0.5) * 2);
}

// ---------- page layout ----------
const title = `${D.scenario.name || 'scenario'} — ${S.optimizer}, seed ${S.seed}`;
const feasibleText = S.feasible ? 'feasible' : 'INFEASIBLE';
document.body.append(
  el('header', {}, el('h1', { text: title }),
    el('span', { class: 'sub', text: `${feasibleText}, fitness ${fmt(S.fitness)}, checker ${S.checker}` + (S.run_id ? `, run ${S.run_id}` : '') })));
const main = el('main');
document.body.append(main);

const sceneBox = el('div', { id: 'scene' });
const legend = el('div', { class: 'legend3d' });
sceneBox.append(legend);
const playButton = el('button', { id: 'play', text: 'Play' });
const slider = el('input', { id: 'time', type: 'range', min: '0', max: String(n - 1), step: '1', value: '0' });
const timeLabel = el('span', { id: 'time-label', class: 'num' });
const speed = el('select', { id: 'speed' });
for (const s of [0.25, 0.5, 1, 2, 4]) speed.append(el('option', { value: String(s), text: `${s}x` }));
speed.value = '1';
const showSq = el('input', { id: 'show-superquadric', type: 'checkbox' });
const colourBy = el('select', { id: 'colour-by' });
colourBy.append(el('option', { value: 'clearance', text: `${S.checker} clearance` }), el('option', { value: 'distance', text: 'exact distance' }));
const track = el('canvas', { id: 'track', title: 'samples in collision: red (checker), purple (inside a true shape)' });
const controls = el('div', {},
  el('div', { class: 'controls' }, playButton, slider, timeLabel),
  track,
  el('div', { class: 'controls' }, el('label', {}, 'speed ', speed), el('label', {}, 'colour links by ', colourBy),
    el('label', {}, showSq, ' superquadric surfaces'),
    el('span', { class: 'muted', text: 'drag: orbit, right-drag: pan, wheel: zoom' })));

const side = el('div');
const left = el('div', {}, sceneBox, controls);
main.append(el('div', { class: 'layout' }, left, side));

// ---------- summary, closest approach, current sample ----------
function closestCard() {
  const card = el('div', { class: 'card', id: 'closest' }, el('h3', { text: 'Closest approach' }));
  const rows = [];
  const obstacleName = (i) => (i >= 0 ? `${i} (${obstacleTypes[i]})` : '—');
  if (D.closest) {
    rows.push(['checker ' + S.checker, { value: D.closest.clearance, field: 'closest.clearance', cls: 'num' },
      { value: D.closest.time, field: 'closest.time', cls: 'num' }, { text: D.closest.link_name, field: 'closest.link' },
      { text: D.closest.other_link >= 0 ? `${D.closest.other_link_name} (self-collision)` : obstacleName(D.closest.obstacle), field: 'closest.obstacle' }]);
  }
  if (D.closest_exact) {
    rows.push(['exact, true shapes', { value: D.closest_exact.distance, field: 'closest_exact.distance', cls: 'num' },
      { value: D.closest_exact.time, field: 'closest_exact.time', cls: 'num' }, { text: D.closest_exact.link_name, field: 'closest_exact.link' },
      { text: obstacleName(D.closest_exact.obstacle), field: 'closest_exact.obstacle' }]);
  }
  if (!rows.length) card.append(el('div', { class: 'muted', text: 'no obstacles' }));
  else {
    card.append(table(['measure', 'mm', 't (s)', 'link', 'obstacle'], rows));
    const go = (k) => () => setSample(k);
    card.append(el('div', { class: 'controls' },
      D.closest ? el('button', { id: 'goto-closest', text: 'go to checker closest', onclick: go(D.closest.sample) }) : null,
      D.closest_exact ? el('button', { id: 'goto-closest-exact', text: 'go to exact closest', onclick: go(D.closest_exact.sample) }) : null));
  }
  const inCollision = D.collision.filter(Boolean).length;
  const inside = D.times.filter((_, k) => minOver(D.distance, k) < 0).length;
  card.append(el('div', {},
    el('span', { class: inCollision ? 'bad' : 'good', id: 'collision-count', text: `${inCollision} of ${n} samples in collision (checker)` }),
    el('br'),
    el('span', { class: inside ? 'bad' : 'good', id: 'inside-count', text: `${inside} of ${n} samples inside a true shape (exact distance < 0)` })));
  if (inside && !inCollision)
    card.append(el('div', { class: 'muted', text: 'The checker\'s superquadric cuts the box\'s edges: the arm passes through a corner region it does not see.' }));
  return card;
}
function minOver(rows, k) {
  let m = Infinity;
  for (const r of rows) if (r[k] !== null && r[k] < m) m = r[k];
  return m;
}

const current = el('div', { class: 'card', id: 'current' });
side.append(closestCard(), current);

function summaryCard() {
  const certified = S.certified_collision_free;
  const rows = [
    ['optimizer', { text: S.optimizer, field: 'optimizer' }],
    ['seed', { value: S.seed, field: 'seed' }],
    ['checker', { text: S.checker, field: 'checker' }],
    ['fitness', { value: S.fitness, field: 'fitness', cls: 'num' }],
    ['feasible', { text: fmt(S.feasible), field: 'feasible', cls: S.feasible ? 'good' : 'bad' }],
    // Against what, in result.json's words: a superquadric's certificate is not one for the true box.
    ['certified over [0, T]', { text: fmt(certified) + (D.certification && D.certification.against ? ', against ' + D.certification.against : ''), field: 'certified_collision_free', cls: certified ? 'good' : 'bad' }],
    ['continuous min clearance (mm)', { value: S.continuous_min_clearance, field: 'continuous_min_clearance', cls: 'num' }],
    ['min clearance at samples (mm)', { value: S.min_clearance, field: 'min_clearance', cls: 'num' }],
    ['min exact distance at samples (mm)', { value: S.min_distance, field: 'min_distance', cls: 'num' }],
    ['f_theta (rad)', { value: S.f_theta, field: 'f_theta', cls: 'num' }],
    ['f_c (mm)', { value: S.f_c, field: 'f_c', cls: 'num' }],
    ['max |velocity| (rad/s)', { value: S.max_velocity, field: 'max_velocity', cls: 'num' }],
    ['max |accel.| (rad/s²)', { value: S.max_acceleration, field: 'max_acceleration', cls: 'num' }],
    ['evaluations', { value: S.evaluations, field: 'evaluations', cls: 'num' }],
    ['wall time (s)', { value: S.wall_seconds, field: 'wall_seconds', cls: 'num' }],
    ['stopped by', { text: S.stop_reason, field: 'stop_reason' }],
    ['G', { text: S.params.map((x) => fmt(x)).join(', '), field: 'params', cls: 'wrap' }],
  ];
  if (D.certification && D.certification.statement) rows.push(['certification', { text: D.certification.statement, field: 'certification.statement', cls: 'wrap' }]);
  else if (D.certification && D.certification.note) rows.push(['certification note', D.certification.note]);  // result.json from before the statement
  const card = el('div', { class: 'card', id: 'summary' }, el('h3', { text: 'Run' }), table(['', ''], rows));
  const conv = el('div', { id: 'convergence' });
  card.append(el('div', { class: 'plot-title', text: 'Convergence: best fitness by evaluations' }), conv);
  return [card, conv];
}
const [summary, convBox] = summaryCard();
side.append(summary);

// Built once; each frame only rewrites the cells' text (rebuilding the table per frame cost the
// page a style, layout and paint of the whole card).
const currentTitle = el('span'), currentState = el('span');
const currentCells = [];
{
  const rows = [];
  for (let i = 0; i < links; ++i) {
    const c = el('span'), d = el('span');
    currentCells.push([c, d]);
    rows.push([D.links[i], { node: c, cls: 'num' }, { node: d, cls: 'num' }]);
  }
  current.append(el('h3', {}, currentTitle, currentState), table(['link', `${S.checker} (mm)`, 'exact (mm)'], rows, { id: 'link-table' }));
}
function setText(node, text, cls) {
  if (node.textContent !== text) node.textContent = text;
  if (node.className !== cls) node.className = cls;
}
function updateCurrent(k) {
  for (let i = 0; i < links; ++i) {
    const c = D.clearance[i][k], d = D.distance[i][k];
    setText(currentCells[i][0], fmt(c), c !== null && c <= 0 ? 'bad' : '');
    setText(currentCells[i][1], fmt(d), d !== null && d < 0 ? 'bad' : '');
  }
  setText(currentTitle, `Sample ${k} at t = ${fmt(D.times[k])} s: `, '');
  if (D.collision[k]) setText(currentState, 'in collision (checker)', 'bad');
  else if (minOver(D.distance, k) < 0) setText(currentState, 'inside a true shape', 'bad');
  else setText(currentState, 'clear', 'good');
}

// ---------- 3D scene ----------
// In software WebGL (SwiftShader, llvmpipe: no GPU) multisampling more than doubles the cost of a
// frame and a high-DPI canvas would quadruple it, so the scene is drawn without either there to keep playback at
// the display's rate; with a GPU both stay on.
function softwareWebGL() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}
const software = softwareWebGL();
const renderer = new THREE.WebGLRenderer({ antialias: !software });
const basePixelRatio = software ? 1 : Math.min(2, window.devicePixelRatio || 1);
renderer.setPixelRatio(basePixelRatio);
renderer.setClearColor(colors.background);
sceneBox.append(renderer.domElement);
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(40, 1, 1, 1e5);
camera.up.set(0, 0, 1); // the robot's base frame has z up
scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(1000, -600, 1500);
scene.add(sun);

// Extent of everything, to place the camera and the floor grid.
const bounds = new THREE.Box3();
for (const p of D.poses) for (let i = 0; i < p.length; i += 3) bounds.expandByPoint(new THREE.Vector3(p[i], p[i + 1], p[i + 2]));
const obstacleGroup = new THREE.Group();
scene.add(obstacleGroup);
const obstacleMaterial = new THREE.MeshLambertMaterial({ color: colors.obstacle, transparent: true, opacity: 0.55, depthWrite: false });
const edgeMaterial = new THREE.LineBasicMaterial({ color: 0x1d3f8a });
function placeObstacle(mesh, o) {
  mesh.position.set(...o.center);
  if (o.rotation) {
    const r = o.rotation;
    mesh.quaternion.setFromRotationMatrix(new THREE.Matrix4().set(r[0][0], r[0][1], r[0][2], 0, r[1][0], r[1][1], r[1][2], 0, r[2][0], r[2][1], r[2][2], 0, 0, 0, 0, 1));
  }
}
for (const o of D.scenario.obstacles) {
  let geometry;
  if (o.type === 'box') geometry = new THREE.BoxGeometry(...o.size);
  else if (o.type === 'sphere') geometry = new THREE.SphereGeometry(o.radius, 32, 16);
  else geometry = new THREE.CylinderGeometry(o.radius, o.radius, o.length, 32).rotateX(Math.PI / 2); // local axis z
  const mesh = new THREE.Mesh(geometry, obstacleMaterial);
  mesh.renderOrder = 1;
  mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30), edgeMaterial));
  placeObstacle(mesh, o);
  obstacleGroup.add(mesh);
  mesh.geometry.computeBoundingBox();
  bounds.union(mesh.geometry.boundingBox.clone().applyMatrix4(mesh.matrixWorld.compose(mesh.position, mesh.quaternion, mesh.scale)));
}

// The checker's superquadric surfaces sum |x_k / h_k|^e_k = 1, by pushing each vertex of a sphere
// along its direction onto the surface (bisection on the radius: the sum grows with it).
const sqGroup = new THREE.Group();
sqGroup.visible = false;
scene.add(sqGroup);
D.superquadrics.forEach((sq, i) => {
  const geometry = new THREE.SphereGeometry(1, 96, 48);
  const pos = geometry.attributes.position;
  const v = new THREE.Vector3();
  for (let j = 0; j < pos.count; ++j) {
    v.fromBufferAttribute(pos, j);
    const f = (r) => Math.abs(r * v.x / sq.half[0]) ** sq.exponent[0] + Math.abs(r * v.y / sq.half[1]) ** sq.exponent[1] + Math.abs(r * v.z / sq.half[2]) ** sq.exponent[2];
    let lo = 0, hi = Math.max(...sq.half) * 2;
    for (let it = 0; it < 50; ++it) { const mid = 0.5 * (lo + hi); if (f(mid) > 1) hi = mid; else lo = mid; }
    pos.setXYZ(j, v.x * lo, v.y * lo, v.z * lo);
  }
  geometry.computeVertexNormals();
  const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ color: colors.superquadric, transparent: true, opacity: 0.35, depthWrite: false }));
  mesh.add(new THREE.LineSegments(new THREE.WireframeGeometry(geometry), new THREE.LineBasicMaterial({ color: 0x9c7a00, transparent: true, opacity: 0.25 })));
  placeObstacle(mesh, D.scenario.obstacles[i]);
  sqGroup.add(mesh);
});

// The arm: one capsule (cylinder and two end spheres) per link, in the link's clearance colour. A
// robot with capsules lists them over the pose's points (a == b: a sphere); else link i is the
// polyline's segment [i, i + 1] with the link radius.
const capsules = D.scenario.robot.capsules ||
  Array.from({ length: links }, (_, i) => ({ a: i, b: i + 1, radius: D.scenario.robot.link_radius }));
const drawnRadius = D.scenario.robot.capsules || D.scenario.robot.link_radius > 0 ? 0 : 12;
// The links are a few dozen pixels wide: 16 sides look round, with under half the triangles of 24
// (the cylinders' ends are inside the spheres, so they have none).
const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 16, 1, true);
const unitSphere = new THREE.SphereGeometry(1, 16, 8);
const linkMeshes = [];
for (let i = 0; i < links; ++i) {
  const material = new THREE.MeshLambertMaterial({ color: colors.clear });
  const body = new THREE.Mesh(unitCylinder, material);
  const capA = new THREE.Mesh(unitSphere, material), capB = new THREE.Mesh(unitSphere, material);
  for (const m of [capA, capB]) m.scale.setScalar(drawnRadius || capsules[i].radius || 12);
  scene.add(body, capA, capB);
  linkMeshes.push({ body, capA, capB, material });
}
const base = new THREE.Mesh(new THREE.CylinderGeometry(60, 70, 20, 32).rotateX(Math.PI / 2), new THREE.MeshLambertMaterial({ color: 0x555d66 }));
base.position.set(0, 0, -10);
scene.add(base);

// End-effector path, red where the checker finds the arm in collision; and markers of every
// sample inside a true shape.
{
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(D.tip, 3));
  const col = [], pathColor = new THREE.Color(colors.path), hitColor = new THREE.Color(colors.pathCollision);
  for (let k = 0; k < n; ++k) { const c = D.collision[k] ? hitColor : pathColor; col.push(c.r, c.g, c.b); }
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
  scene.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ vertexColors: true })));
  const inside = [];
  for (let k = 0; k < n; ++k) if (minOver(D.distance, k) < 0 || D.collision[k]) inside.push(D.tip[3 * k], D.tip[3 * k + 1], D.tip[3 * k + 2]);
  if (inside.length) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(inside, 3));
    scene.add(new THREE.Points(g, new THREE.PointsMaterial({ color: 0x7b2cbf, size: 7, sizeAttenuation: false })));
  }
}
// Closest approach: a segment between the link's point and the obstacle's nearest surface point.
function closestMarker(c, color) {
  if (!c || !c.points) return null;
  const a = new THREE.Vector3(...c.points.link_point), b = new THREE.Vector3(...c.points.obstacle_point);
  const g = new THREE.BufferGeometry().setFromPoints([a, b]);
  const group = new THREE.Group();
  group.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color, depthTest: false })));
  for (const p of [a, b]) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(6, 12, 8), new THREE.MeshBasicMaterial({ color, depthTest: false }));
    m.position.copy(p);
    group.add(m);
  }
  group.renderOrder = 5;
  group.visible = false;
  scene.add(group);
  return { group, sample: c.sample };
}
const markers = [closestMarker(D.closest, colors.closest), closestMarker(D.closest_exact, 0x7b2cbf)].filter(Boolean);

legend.innerHTML = `<b>links by clearance:</b><span class="swatch" style="background:${colors.contact}"></span>≤ 0 mm` +
  `<span class="swatch" style="background:${colors.warn}"></span>${clearScale / 2} mm<span class="swatch" style="background:${colors.clear}"></span>≥ ${clearScale} mm` +
  `<br><span class="swatch" style="background:${colors.obstacle}"></span>obstacle<span class="swatch" style="background:${colors.path}"></span>end-effector path` +
  `<span class="swatch" style="background:#7b2cbf"></span>inside / closest (exact)` +
  (drawnRadius === 0 ? '' : `<br><span class="muted">link radius 0: links drawn ${drawnRadius} mm thick</span>`);

// Camera: looking at the middle of everything from the front-right, above.
const center = bounds.getCenter(new THREE.Vector3());
const size = bounds.getSize(new THREE.Vector3()).length();
camera.position.copy(center).add(new THREE.Vector3(0.9, -1.3, 0.8).normalize().multiplyScalar(size * 1.25));
camera.near = size / 100; camera.far = size * 20;
const orbit = new OrbitControls(camera, renderer.domElement);
orbit.target.copy(center);
orbit.update();
const grid = new THREE.GridHelper(Math.ceil(size / 100) * 200, Math.ceil(size / 100) * 2, 0xb0b8c0, 0xdde2e7);
grid.rotateX(Math.PI / 2);
grid.position.set(Math.round(center.x / 100) * 100, Math.round(center.y / 100) * 100, Math.min(0, bounds.min.z));
scene.add(grid);

const up = new THREE.Vector3(0, 1, 0), a = new THREE.Vector3(), b = new THREE.Vector3(), dir = new THREE.Vector3(), tmp = new THREE.Color();
function poseScene(k) {
  const p = D.poses[k];
  const measure = colourBy.value === 'distance' ? D.distance : D.clearance;
  for (let i = 0; i < links; ++i) {
    const ia = capsules[i].a, ib = capsules[i].b, r = drawnRadius || capsules[i].radius || 12;
    a.set(p[3 * ia], p[3 * ia + 1], p[3 * ia + 2]);
    b.set(p[3 * ib], p[3 * ib + 1], p[3 * ib + 2]);
    const m = linkMeshes[i];
    dir.subVectors(b, a);
    const length = dir.length();
    m.body.position.addVectors(a, b).multiplyScalar(0.5);
    if (length > 0) m.body.quaternion.setFromUnitVectors(up, dir.divideScalar(length));
    m.body.scale.set(r, Math.max(length, 1e-6), r);
    m.capA.position.copy(a);
    m.capB.position.copy(b);
    m.material.color.copy(clearanceColor(measure[i][k], tmp));
  }
  for (const mk of markers) mk.group.visible = mk.sample === k;
}

// ---------- plots ----------
const plotsBox = el('div', { class: 'grid', id: 'plots' });
main.append(el('h2', { text: 'Joints and clearance' }), plotsBox);
const timePlots = [];
function cursorPlugin() {
  let line;
  return {
    hooks: {
      init: (u) => {
        line = el('div', { class: 'cursor-line' });
        u.over.append(line);
        u.over.addEventListener('click', () => { if (u.cursor.idx !== null && u.cursor.idx !== undefined) setSample(u.cursor.idx); });
      },
      draw: (u) => moveCursor(u, line),
      setSize: (u) => moveCursor(u, line),
    },
    move: () => line,
  };
}
// A transform moves the cursor without a layout of the page.
function moveCursor(u, line) {
  if (line) line.style.transform = `translateX(${u.valToPos(D.times[currentSample], 'x')}px)`;
}
function timePlot(titleText, unit, seriesData, seriesOpts, id) {
  const box = el('div', { class: 'card', id });
  box.append(el('div', { class: 'plot-title', text: titleText }));
  const holder = el('div');
  box.append(holder);
  plotsBox.append(box);
  const plugin = cursorPlugin();
  const u = plot(holder, {
    height: 210,
    plugins: [plugin],
    scales: { x: { time: false } },
    axes: [{ label: 't (s)' }, { label: unit, size: 60 }],
    series: [{ label: 't', value: (u, v) => fmt(v) }, ...seriesOpts],
    cursor: { drag: { x: true, y: false } },
  }, [D.times, ...seriesData]);
  timePlots.push({ u, plugin });
  return u;
}
// A joint's plot with its limits as dashed lines (one pair per distinct limit).
function jointPlot(kind, titleText, unit, limitsOf) {
  const series = [], data = [];
  for (let j = 0; j < dof; ++j) {
    series.push({ label: `${kind}${j + 1}`, stroke: palette[j % palette.length], width: 1.5, value: (u, v) => fmt(v, 4) });
    data.push(D[kind][j]);
  }
  const seen = new Set();
  for (let j = 0; j < dof; ++j) {
    const lim = limitsOf(j);
    if (!lim) continue;
    const key = lim.join(',');
    if (seen.has(key)) continue;
    seen.add(key);
    const same = [...Array(dof).keys()].filter((i) => { const l = limitsOf(i); return l && l.join(',') === key; });
    const color = same.length === dof ? '#d62728' : palette[j % palette.length];
    const who = same.length === dof ? 'all' : same.map((i) => i + 1).join(',');
    for (const [side, v] of [['upper', lim[1]], ['lower', lim[0]]]) {
      series.push({ label: `${side} limit (${who})`, stroke: color, dash: [6, 4], width: 1, value: () => fmt(v) });
      data.push(D.times.map(() => v));
    }
  }
  return timePlot(titleText, unit, data, series, `plot-${kind}`);
}
const lim = D.limits;
jointPlot('q', 'Joint angles q', 'rad', (j) => lim.position[j]);
jointPlot('qd', 'Joint velocities qd', 'rad/s', (j) => [-lim.velocity[j], lim.velocity[j]]);
jointPlot('qdd', 'Joint accelerations qdd', 'rad/s²', (j) => [-lim.acceleration[j], lim.acceleration[j]]);
if (D.scenario.obstacles.length) {
  const series = [], data = [];
  for (let i = 0; i < links; ++i) {
    series.push({ label: `link ${i}`, stroke: palette[i % palette.length], width: 1.5, value: (u, v) => fmt(v, 4) });
    data.push(D.clearance[i]);
  }
  series.push({ label: 'exact, min over links', stroke: '#7b2cbf', dash: [4, 3], width: 1.5, value: (u, v) => fmt(v, 4) });
  data.push(D.times.map((_, k) => minOver(D.distance, k)));
  series.push({ label: 'contact', stroke: '#d62728', width: 1, value: () => '0' });
  data.push(D.times.map(() => 0));
  timePlot(`Clearance per link (${S.checker}) and exact distance`, 'mm', data, series, 'plot-clearance');
}
if (D.history.length) {
  const xs = D.history.map((h) => h.evaluations), ys = D.history.map((h) => h.best_fitness);
  plot(convBox, {
    height: 170,
    scales: { x: { time: false } },
    axes: [{ label: 'evaluations' }, { label: 'fitness', size: 60 }],
    series: [{ label: 'evaluations' }, { label: 'best fitness', stroke: '#1f77b4', width: 1.5, paths: plotStepped(), value: (u, v) => fmt(v) }],
  }, [xs, ys]);
}
function plotStepped() {
  return uPlot.paths.stepped({ align: 1 });
}

// The slider's track: samples in collision (checker) red, inside a true shape purple.
function drawTrack() {
  const w = track.clientWidth, h = 10;
  track.width = w; track.height = h;
  const g = track.getContext('2d');
  g.fillStyle = '#e6e9ed'; g.fillRect(0, 0, w, h);
  for (let k = 0; k < n; ++k) {
    const x = (k / Math.max(1, n - 1)) * (w - 1);
    if (D.collision[k]) { g.fillStyle = colors.pathCollision; g.fillRect(x - 1, 0, 3, h / 2); }
    if (minOver(D.distance, k) < 0) { g.fillStyle = '#7b2cbf'; g.fillRect(x - 1, h / 2, 3, h / 2); }
  }
}

// ---------- adaptive render scale (software WebGL only) ----------
// Software rasterisation costs per pixel, so while playing the canvas is drawn at a lower internal
// resolution when frames come slower than the display's rate, and CSS stretches it to its size.
// Every `scaleWindow` ms of playback the mean interval between animation frames is compared with
// `slowInterval`: slower lowers the scale a step; faster for `raisePatience` windows in a row tries a
// step up, and a step up that is slow again at once doubles the patience before the next try (so a
// machine that cannot afford it is not asked every few seconds). A still frame is always drawn at
// full resolution (screenshots, inspection). With a GPU the scale stays 1.
const scaleSteps = [1, 0.75, 0.5];
const scaleWindow = 500, slowInterval = 17; // ms; 60 frames/s is 16.7, 17 is 58.8 frames/s
const scaleLabel = el('div', { id: 'render-scale', class: 'render-scale' });
if (software) sceneBox.append(scaleLabel);
let scaleStep = 0, drawnScale = 1, raisePatience = 4, fastWindows = 0, justRaised = false, windowStart = null, windowFrames = 0;
scaleLabel.style.display = 'none';
function applyScale(scale) {
  if (scale === drawnScale) return;
  drawnScale = scale;
  renderer.setPixelRatio(basePixelRatio * scale); // keeps the CSS size, resizes the drawing buffer
  scaleLabel.textContent = `software WebGL: drawn at ${Math.round(scale * 100)}% resolution while playing`;
  scaleLabel.style.display = scale < 1 ? '' : 'none';
}
function adaptScale(now) {
  if (!software) return;
  if (windowStart === null) { windowStart = now; windowFrames = 0; return; }
  windowFrames += 1;
  const elapsed = now - windowStart;
  if (elapsed < scaleWindow) return;
  const mean = elapsed / windowFrames;
  windowStart = now; windowFrames = 0;
  if (mean > 250) return; // a hidden tab's throttled frames say nothing about the drawing
  const slow = mean > slowInterval;
  if (slow) {
    fastWindows = 0;
    if (justRaised) raisePatience = Math.min(raisePatience * 2, 128);
    justRaised = false;
    if (scaleStep + 1 < scaleSteps.length) ++scaleStep;
  } else {
    justRaised = false;
    if (scaleStep > 0 && ++fastWindows >= raisePatience) { --scaleStep; fastWindows = 0; justRaised = true; }
  }
  applyScale(scaleSteps[scaleStep]);
}

// ---------- state and loop ----------
let currentSample = 0, playing = false, playTime = 0, lastNow = null, dirty = true, frames = 0, scheduled = false;
// Animation frames are asked for only while playing or when something changed, so a still page
// costs nothing between events.
function schedule() {
  if (!scheduled) { scheduled = true; requestAnimationFrame(frame); }
}
function redraw() { dirty = true; schedule(); }
function setSample(k) {
  currentSample = Math.max(0, Math.min(n - 1, Math.round(k)));
  playTime = D.times[currentSample];
  slider.value = String(currentSample);
  redraw();
}
function sampleAt(t) {
  // Samples are equally spaced over [0, T].
  return Math.round((t / duration) * (n - 1));
}
function resize() {
  const w = sceneBox.clientWidth, h = sceneBox.clientHeight;
  renderer.setSize(w, h, true);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  drawTrack();
  redraw();
}
new ResizeObserver(resize).observe(sceneBox);
slider.addEventListener('input', () => { setSample(Number(slider.value)); });
playButton.addEventListener('click', () => (playing ? pause() : play()));
showSq.addEventListener('change', () => { sqGroup.visible = showSq.checked; redraw(); });
colourBy.addEventListener('change', () => { shownSample = -1; redraw(); });
orbit.addEventListener('change', redraw);
function play() {
  if (currentSample >= n - 1) setSample(0);
  playing = true; lastNow = null; playButton.textContent = 'Pause';
  windowStart = null;
  applyScale(scaleSteps[scaleStep]);
  schedule();
}
function pause() { playing = false; playButton.textContent = 'Play'; applyScale(1); redraw(); }
// While playing, the text (the link table, the time) follows at most every `textEvery` ms: nobody
// reads numbers changing 60 times a second, and rewriting them each frame cost the page a style,
// layout and paint per frame. The scene, the slider and the plot cursors follow every frame; when
// paused, everything shows the current sample at once.
const textEvery = 100;
let shownSample = -1, textSample = -1, textShownAt = -Infinity;
function frame(now) {
  scheduled = false;
  if (playing) {
    schedule();
    if (lastNow !== null) playTime += ((now - lastNow) / 1000) * Number(speed.value);
    lastNow = now;
    adaptScale(now);
    if (playTime >= duration) { playTime = duration; pause(); }
    const k = sampleAt(playTime);
    // Samples are drawn as they are (no interpolation), so a frame is drawn only when the sample
    // changes: at 1x the 101-sample paper plan needs 10 frames a second, not the display's 60.
    if (k !== currentSample) { currentSample = k; slider.value = String(k); dirty = true; }
  }
  if (textSample !== currentSample && (!playing || now - textShownAt >= textEvery)) {
    textSample = currentSample;
    textShownAt = now;
    updateCurrent(currentSample);
    timeLabel.textContent = `t = ${D.times[currentSample].toFixed(3)} s  (sample ${currentSample} of ${n - 1})`;
  }
  if (!dirty) return;
  dirty = false;
  if (shownSample !== currentSample) {
    shownSample = currentSample;
    poseScene(currentSample);
    for (const { u, plugin } of timePlots) moveCursor(u, plugin.move());
  }
  renderer.render(scene, camera);
  frames += 1;
}
resize();
setSample(0);

// For the browser tests and for scripting the page from the console.
window.sexticView = {
  data: D, colors, setSample, play, pause,
  sample: () => currentSample,
  playing: () => playing,
  frames: () => frames,
  // Draws the scene now; the canvas keeps no copy of its frame (preserveDrawingBuffer costs a
  // copy per frame), so read its pixels in the same task.
  renderFrame: () => renderer.render(scene, camera),
  renderer,
  software,
  // The scale the canvas is drawn at now (1 when paused or with a GPU), and the one playing uses.
  renderScale: () => drawnScale,
  playbackScale: () => scaleSteps[scaleStep],
};
