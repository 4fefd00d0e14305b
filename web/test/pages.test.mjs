// Browser tests of view.html and report.html, run by ctest:
//   node test/pages.test.mjs SEXTIC_BINARY SOURCE_DIR WORK_DIR
// Plans the paper scenario and a two-solver bench with the built binary, opens the pages in
// headless Debian Chromium and checks what they show against result.json and summary.csv.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { launch, open } from './browser.mjs';
import { measurePlayback, describe } from './measure.mjs';

const [binary, sourceDir, workDir] = process.argv.slice(2);
if (!binary || !sourceDir || !workDir) throw new Error('usage: pages.test.mjs SEXTIC_BINARY SOURCE_DIR WORK_DIR');
fs.rmSync(workDir, { recursive: true, force: true });
fs.mkdirSync(workDir, { recursive: true });
const sextic = (...args) => execFileSync(binary, args, { encoding: 'utf8', cwd: sourceDir });

let failures = 0;
async function check(name, fn) {
  try {
    await fn();
    console.log(`ok   ${name}`);
  } catch (e) {
    failures += 1;
    console.log(`FAIL ${name}\n     ${String(e.stack || e).split('\n').join('\n     ')}`);
  }
}

// Pixel classes by hue, so that lighting and transparency do not matter.
function rgbToHsv(r, g, b) {
  const max = Math.max(r, g, b), min = Math.min(r, g, b), d = max - min;
  let h = 0;
  if (d > 0) {
    if (max === r) h = ((g - b) / d) % 6;
    else if (max === g) h = (b - r) / d + 2;
    else h = (r - g) / d + 4;
    h *= 60;
    if (h < 0) h += 360;
  }
  return [h, max === 0 ? 0 : d / max, max / 255];
}
// Counts of a canvas screenshot's pixels by class, from raw RGBA read in the page.
async function pixelClasses(page) {
  return page.evaluate(() => {
    const src = window.sexticView.renderer.domElement;
    window.sexticView.renderFrame(); // the drawing buffer is kept only until the frame is shown
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const px = g.getImageData(0, 0, c.width, c.height).data;
    return { width: c.width, height: c.height, data: Array.from(px) };
  }).then(({ width, height, data }) => {
    const counts = { total: width * height, background: 0, green: 0, orange: 0, blue: 0, other: 0 };
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (r > 245 && g > 245 && b > 245) { counts.background++; continue; }
      const [h, s, v] = rgbToHsv(r, g, b);
      if (s < 0.25 || v < 0.15) counts.other++;
      else if (h >= 90 && h < 160) counts.green++;      // a clear link (#2ca02c)
      else if (h >= 15 && h < 50) counts.orange++;      // a link within 50 mm (#ff9f1c blends)
      else if (h >= 205 && h < 240) counts.blue++;      // an obstacle (#3d6fd6)
      else counts.other++;
    }
    return { counts, data };
  });
}
const shown = (page, field) => page.$eval(`[data-field="${field}"]`, (e) => e.textContent);
// The page shows 6 significant digits.
function assertShown(text, value, what) {
  assert.ok(Math.abs(Number(text) - value) <= 5e-6 * Math.abs(value) + 1e-12, `${what}: page shows ${text}, result.json has ${value}`);
}

const planDir = path.join(workDir, 'paper');
sextic('plan', 'configs/paper.yaml', '--out', planDir, '--threads', '1');
const viewFile = path.join(planDir, 'view.html');
const result = JSON.parse(fs.readFileSync(path.join(planDir, 'result.json'), 'utf8'));

await check('view.html of the paper plan is one file under 2 MB that loads nothing from elsewhere', async () => {
  const html = fs.readFileSync(viewFile, 'utf8');
  assert.ok(html.length < 2e6, `${html.length} bytes`);
  assert.ok(!/<script[^>]+src=/i.test(html) && !/<link[^>]+href=/i.test(html), 'the page references another file');
});

await check('sextic view DIR writes the same view.html as plan --out', async () => {
  const copy = path.join(workDir, 'again');
  fs.mkdirSync(copy);
  fs.copyFileSync(path.join(planDir, 'result.json'), path.join(copy, 'result.json'));
  sextic('view', copy);
  assert.equal(fs.readFileSync(path.join(copy, 'view.html'), 'utf8'), fs.readFileSync(viewFile, 'utf8'));
});

const browser = await launch();
try {
  const problems = [];
  const page = await open(browser.context, viewFile, problems);
  await page.waitForFunction(() => window.sexticView && window.sexticView.frames() > 0, null, { timeout: 30000 });

  await check('view.html loads without console errors', async () => {
    await page.waitForTimeout(300);
    assert.deepEqual(problems, []);
  });

  let first;
  await check('the 3D canvas is drawn, with the arm (green and orange links) and the box (blue)', async () => {
    first = await pixelClasses(page);
    const { counts } = first;
    assert.ok(counts.background < 0.97 * counts.total, `only ${counts.total - counts.background} pixels drawn`);
    assert.ok(counts.green > 500, `green link pixels: ${counts.green}`);
    assert.ok(counts.blue > 5000, `obstacle pixels: ${counts.blue}`);
  });

  await check('moving the slider poses the arm at that sample and redraws the frame', async () => {
    const k = result.evaluation.min_clearance_time / result.scenario.motion.duration * (result.scenario.motion.samples - 1);
    await page.$eval('#time', (e, v) => { e.value = String(v); e.dispatchEvent(new Event('input')); }, Math.round(k));
    await page.waitForFunction((v) => window.sexticView.sample() === v && document.querySelector('#time-label').textContent.includes(`sample ${v} `), Math.round(k));
    await page.waitForTimeout(200);
    const second = await pixelClasses(page);
    let changed = 0;
    for (let i = 0; i < first.data.length; i += 4) if (Math.abs(first.data[i] - second.data[i]) + Math.abs(first.data[i + 1] - second.data[i + 1]) > 30) changed++;
    assert.ok(changed > 2000, `only ${changed} pixels changed`);
    // At the closest approach (9.7 mm in the paper plan) links 3 and 4 turn orange.
    assert.ok(second.counts.orange > 200, `orange pixels at the closest approach: ${second.counts.orange}`);
    const label = await page.$eval('#current h3', (e) => e.textContent);
    assert.ok(label.includes(`t = ${result.evaluation.min_clearance_time} s`), label);
  });

  await check('the run summary shows result.json\'s numbers', async () => {
    for (const f of ['fitness', 'f_theta', 'f_c', 'max_velocity', 'max_acceleration', 'min_clearance', 'continuous_min_clearance', 'wall_seconds'])
      assertShown(await shown(page, f), result[f], f);
    assertShown(await shown(page, 'min_distance'), result.evaluation.min_distance, 'min_distance');
    assert.equal(await shown(page, 'optimizer'), result.optimizer);
    assert.equal(await shown(page, 'checker'), result.checker);
    assert.equal(Number(await shown(page, 'seed')), result.seed);
    assert.equal(Number(await shown(page, 'evaluations')), result.evaluations);
    assert.equal(await shown(page, 'feasible'), result.feasible ? 'yes' : 'no');
    // What was certified against what, in result.json's words (the superquadric's surfaces, not the box).
    assert.equal(await shown(page, 'certified_collision_free'),
      `${result.certified_collision_free ? 'yes' : 'no'}, against ${result.evaluation.certification.against}`);
    assert.equal(await shown(page, 'certification.statement'), result.evaluation.certification.statement);
    assert.ok(result.evaluation.certification.against.includes('may cut into the true shapes'));
    assert.equal(await shown(page, 'stop_reason'), result.stop_reason);
    const g = (await shown(page, 'params')).split(', ').map(Number);
    result.params.forEach((x, i) => assertShown(String(g[i]), x, `G${i + 1}`));
  });

  await check('the closest approach shown is result.json\'s, and the per-link data agree with it', async () => {
    const e = result.evaluation;
    assertShown(await shown(page, 'closest.clearance'), e.min_clearance, 'closest clearance');
    assertShown(await shown(page, 'closest.time'), e.min_clearance_time, 'closest time');
    assert.ok((await shown(page, 'closest.link')).startsWith(`link ${e.min_clearance_link} `));
    assert.ok((await shown(page, 'closest.obstacle')).startsWith(`${e.min_clearance_obstacle} (`));
    assertShown(await shown(page, 'closest_exact.distance'), e.min_distance, 'exact closest distance');
    // The embedded per-sample, per-link clearances are the checker's: their minimum is evaluate()'s
    // (which poses the arm by batched kinematics: equal to rounding).
    const D = await page.evaluate(() => window.sexticView.data);
    const near = (a, b, what) => assert.ok(Math.abs(a - b) <= 1e-9 * (1 + Math.abs(b)), `${what}: ${a} vs ${b}`);
    near(Math.min(...D.clearance.flat()), e.min_clearance, 'smallest link clearance');
    near(Math.min(...D.distance.flat()), e.min_distance, 'smallest exact distance');
    assert.equal(D.collision.filter(Boolean).length, 0);
    // The paper plan passes through the box's corner, which the superquadric does not cover.
    assert.ok(e.min_distance < 0 && e.min_clearance > 0);
    assert.match(await page.$eval('#inside-count', (x) => x.textContent), /^[1-9]\d* of 101 samples inside a true shape/);
  });

  await check('the joint plots and the convergence curve are drawn', async () => {
    for (const id of ['plot-q', 'plot-qd', 'plot-qdd', 'plot-clearance', 'convergence'])
      assert.ok(await page.$(`#${id} canvas`), `no chart in #${id}`);
    // uPlot's legend holds one entry per series: the joints and the limit lines.
    const qdSeries = await page.$$eval('#plot-qd .u-series', (s) => s.map((x) => x.textContent));
    assert.ok(qdSeries.some((s) => s.includes('upper limit') && s.includes('0.5')), qdSeries.join(' | '));
  });

  await check('play advances the time', async () => {
    await page.click('#goto-closest');
    const before = await page.evaluate(() => window.sexticView.sample());
    await page.click('#play');
    await page.waitForTimeout(600);
    const after = await page.evaluate(() => window.sexticView.sample());
    assert.ok(after > before, `${before} -> ${after}`);
    await page.click('#play');
  });

  await check('colouring by exact distance turns the link inside the box red at once', async () => {
    // The paper plan's link 3 is inside the box's true corner at the exact closest approach, while
    // its checker clearance stays positive: red appears only when colouring by exact distance.
    const red = (px) => {
      let count = 0;
      for (let i = 0; i < px.data.length; i += 4) {
        const [h, s] = rgbToHsv(px.data[i], px.data[i + 1], px.data[i + 2]);
        if ((h < 12 || h >= 350) && s > 0.6) count++;
      }
      return count;
    };
    await page.click('#goto-closest-exact');
    await page.waitForTimeout(200);
    const byClearance = red(await pixelClasses(page));
    await page.selectOption('#colour-by', 'distance');
    await page.waitForTimeout(200);
    const byDistance = red(await pixelClasses(page));
    await page.selectOption('#colour-by', 'clearance');
    assert.ok(byDistance > byClearance + 200, `red pixels: ${byClearance} by clearance, ${byDistance} by exact distance`);
  });

  await check('the superquadric surfaces can be shown', async () => {
    const before = await pixelClasses(page);
    await page.check('#show-superquadric');
    await page.waitForTimeout(200);
    const after = await pixelClasses(page);
    let yellow = 0;
    for (let i = 0; i < after.data.length; i += 4) {
      const [h, s] = rgbToHsv(after.data[i], after.data[i + 1], after.data[i + 2]);
      if (h >= 40 && h < 60 && s > 0.3) yellow++;
    }
    assert.ok(yellow > 1000, `superquadric pixels: ${yellow}`);
    assert.ok(after.counts.blue < before.counts.blue);
  });

  await check('no console errors after interacting', async () => assert.deepEqual(problems, []));
  await page.close();

  // ---- frame rate of a 1001-sample replay ----
  // Printed, not asserted: the rate depends on the machine's load (scripts/view_fps.sh repeats the
  // measurement). What must hold is that playing draws frames and moves through the samples.
  await check('a 1001-sample replay plays (frame rate printed)', async () => {
    const config = fs.readFileSync(path.join(sourceDir, 'configs', 'paper.yaml'), 'utf8');
    const dense = config.replace(/^  samples: 101$/m, '  samples: 1001');
    assert.notEqual(dense, config, 'configs/paper.yaml has no "  samples: 101" line');
    fs.writeFileSync(path.join(workDir, 'paper-1001.yaml'), dense);
    const denseDir = path.join(workDir, 'paper-1001');
    sextic('plan', path.join(workDir, 'paper-1001.yaml'), '--out', denseDir, '--threads', '1');
    const denseProblems = [];
    const replay = await open(browser.context, path.join(denseDir, 'view.html'), denseProblems);
    await replay.waitForFunction(() => window.sexticView && window.sexticView.frames() > 0, null, { timeout: 30000 });
    const r = await measurePlayback(replay, 3000, browser.profile);
    console.log(`     view.html, ${r.samples} samples: ${describe(r)}`);
    assert.equal(r.samples, 1001);
    assert.ok(r.fps > 0 && r.advanced > 0, `frames/s ${r.fps}, samples shown ${r.advanced}`);
    // While playing, software WebGL may draw at a lower scale (and says so); paused, the still frame
    // is drawn at full resolution again and the note is gone.
    assert.ok([1, 0.75, 0.5].includes(r.scale), `render scale ${r.scale}`);
    assert.equal(r.scaleText, r.scale < 1 ? `software WebGL: drawn at ${r.scale * 100}% resolution while playing` : '');
    if (r.scale < 1) assert.deepEqual(r.playCanvas, r.canvas.map((x) => Math.floor(x * r.scale)));
    const still = await replay.evaluate(() => {
      const v = window.sexticView, c = v.renderer.domElement, label = document.querySelector('#render-scale');
      return { software: v.software, scale: v.renderScale(), size: [c.width, c.height], css: [c.clientWidth, c.clientHeight],
        label: label ? label.style.display : 'none' };
    });
    assert.equal(still.scale, 1);
    if (still.software) assert.deepEqual(still.size, still.css); // pixel ratio 1 in software WebGL
    assert.equal(still.label, 'none');
    assert.deepEqual(denseProblems, []);
    await replay.close();
  });

  // ---- the bench report ----
  const benchDir = path.join(workDir, 'bench');
  sextic('bench', path.join(sourceDir, 'tests', 'web', 'mini_suite.yaml'), '--out', benchDir, '--quiet', '--threads', '1');
  const summaryCsv = fs.readFileSync(path.join(benchDir, 'summary.csv'), 'utf8').trim().split('\n').map((l) => l.split(','));
  const reportProblems = [];
  const report = await open(browser.context, path.join(benchDir, 'report.html'), reportProblems);
  await report.waitForFunction(() => window.sexticReport, null, { timeout: 30000 });

  await check('report.html loads without console errors and draws its plots', async () => {
    await report.waitForTimeout(300);
    assert.deepEqual(reportProblems, []);
    assert.equal(await report.$$eval('section[data-scenario]', (s) => s.length), 1);
    assert.ok(await report.$('[id$="-convergence"] canvas'));
    assert.ok(await report.$('[id$="-ecdf"] canvas'));
  });

  await check('report.html\'s summary table shows summary.csv\'s medians', async () => {
    const header = summaryCsv[0];
    const col = (name) => header.indexOf(name);
    assert.ok(col('median') >= 0 && col('solver') >= 0, header.join(','));
    const rows = await report.$$eval('table.summary tbody tr', (trs) => trs.map((tr) => [...tr.children].map((td) => td.textContent)));
    assert.equal(rows.length, summaryCsv.length - 1);
    for (const line of summaryCsv.slice(1)) {
      const row = rows.find((r) => r[0] === line[col('solver')]);
      assert.ok(row, `no row for ${line[col('solver')]}`);
      assertShown(row[8], Number(line[col('median')]), `${line[col('solver')]} median`);
      assertShown(row[6], Number(line[col('best')]), `${line[col('solver')]} best`);
    }
  });

  await check('each group\'s best run links to a replay that opens', async () => {
    const links = await report.$$eval('table.summary a.replay', (a) => a.map((x) => x.getAttribute('href')));
    assert.ok(links.length >= 2, `links: ${links}`);
    const replayProblems = [];
    const replay = await open(browser.context, path.join(benchDir, links[0]), replayProblems);
    await replay.waitForFunction(() => window.sexticView && window.sexticView.frames() > 0, null, { timeout: 30000 });
    const D = await replay.evaluate(() => window.sexticView.data);
    const runs = fs.readFileSync(path.join(benchDir, 'runs.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
    const run = runs.find((r) => r.run_id === D.summary.run_id);
    assert.ok(run, `replay of an unknown run ${D.summary.run_id}`);
    assertShown(await shown(replay, 'fitness'), run.fitness, 'replay fitness');
    assert.deepEqual(replayProblems, []);
    await replay.close();
  });

  await check('a scenario named x<!--<script>y: its view.html still runs its app', async () => {
    const config = path.join(workDir, 'hostile.yaml');
    const paper = fs.readFileSync(path.join(sourceDir, 'configs/paper.yaml'), 'utf8');
    fs.writeFileSync(config, paper.replace('name: paper', 'name: "x<!--<script>y"'));
    const dir = path.join(workDir, 'hostile');
    sextic('plan', config, '--out', dir, '--threads', '1');
    const hostileProblems = [];
    const hostile = await open(browser.context, path.join(dir, 'view.html'), hostileProblems);
    await hostile.waitForFunction(() => window.sexticView && window.sexticView.frames() > 0, null, { timeout: 30000 });
    const D = await hostile.evaluate(() => window.sexticView.data);
    assert.equal(D.scenario.name, 'x<!--<script>y');
    assert.deepEqual(hostileProblems, []);
    await hostile.close();
  });
} finally {
  await browser.close();
}

if (failures) {
  console.log(`${failures} check(s) failed`);
  process.exit(1);
}
console.log('all browser checks passed');
