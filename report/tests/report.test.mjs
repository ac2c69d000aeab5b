// The report of each example, opened in Debian's Chromium (headless, through playwright-core; no
// browser is downloaded): the page loads without a console error, every plot and the 3D view are
// drawn (their screenshots are not blank), the time slider moves the 3D view and the plots' time
// marker, and the numbers on the page are the JSON summary's.
//   COOPDYN=build/coopdyn node --test report/tests/
// COOPDYN_SCREENSHOTS=docs/images also saves one screenshot per kind of run (the README's).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, statSync, mkdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const coopdyn = process.env.COOPDYN ?? join(root, 'build/coopdyn');
const screenshots = process.env.COOPDYN_SCREENSHOTS;
const chromiumPath = process.env.CHROMIUM ?? '/usr/bin/chromium';

// One example of each kind of run, with a number of its summary to find on the page. `viaFolder`
// makes the report with `coopdyn report FOLDER` rather than `run --report`.
const kExamples = [
  { kind: 'simulation', file: 'two-puma560-box.yaml', key: 'max_closure_error_m', plots: 6,
    showing: ['torques-left', 'torques-right', 'internal-forces', 'closure', 'energy'] },
  { kind: 'control', file: 'unseren-two-puma560-transport.yaml', key: 'max_object_position_error_m', plots: 12, viaFolder: true,
    showing: ['tracking', 'internal-left', 'squeeze-left', 'torques-left', 'closure', 'energy'] },
  { kind: 'control', file: 'tinos-terra-passive-joint.yaml', key: 'max_squeeze_force_error_N', plots: 12, screenshot: false,
    showing: ['tracking', 'squeeze-arm1', 'torques-arm2'] },
  { kind: 'load_distribution', file: 'zhao2000-two-puma262-disk.yaml', key: 'object_energy_J', plots: 14,
    showing: ['torque-arm1-0', 'torque-arm2-5', 'input-power', 'absolute-power'] },
  { kind: 'mobile_lift', file: 'deshpande-luntz-three-robot-lift.yaml', key: 'best_share', plots: 7, viaFolder: true,
    showing: ['friction-cone-A', 'tipping-cone-A', 'friction-cone-C', 'share-friction', 'share-tipping'] },
  { kind: 'mobile_lift', file: 'deshpande-luntz-two-robot-lift.yaml', key: 'best_friction', plots: 6, screenshot: false,
    showing: ['friction-cone-A', 'tipping-cone-A', 'friction-cone-B', 'acceleration-friction', 'acceleration-tipping', 'acceleration-traction'] },
  // Two planar 3R arms from a URDF with visual shapes: each arm's five shapes drawn beside the bar.
  { kind: 'simulation', file: 'two-planar-arms-bar.yaml', key: 'max_internal_force_N', plots: 6, screenshot: false,
    replace: ['model: planar3r', `urdf: ${join(root, 'tests/data/planar3r_visuals.urdf')}`], bodies: 11,
    showing: ['torques-arm1', 'torques-arm2', 'closure', 'energy'] },
  { kind: 'general_contacts', file: 'mattone-deluca-finishing-cell.yaml', key: 'max_normal_force_error_N', plots: 13,
    showing: ['normal-scara', 'path-scara', 'friction-scara', 'workpiece', 'contact-error', 'energy', 'torques-scara'] },
];

let browser;
let scratch;

before(async () => {
  scratch = mkdtempSync(join(tmpdir(), 'coopdyn-report-'));
  browser = await chromium.launch({
    executablePath: chromiumPath,
    // WebGL without a GPU: Chromium's software rasteriser, which it no longer falls back to by itself.
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
  });
});

after(async () => {
  await browser?.close();
  rmSync(scratch, { recursive: true, force: true });
});

function makeReport(example) {
  const name = example.file.replace('.yaml', '') + (example.replace ? '-variant' : '');
  const out = join(scratch, name);
  const page = join(scratch, `${name}.html`);
  let scenario = join(root, 'examples', example.file);
  if (example.replace) {
    scenario = join(scratch, `${name}.yaml`);
    writeFileSync(scenario, readFileSync(join(root, 'examples', example.file), 'utf8').replaceAll(...example.replace));
  }
  if (example.viaFolder) {
    execFileSync(coopdyn, ['run', scenario, '--quiet', '--out', out]);
    execFileSync(coopdyn, ['report', out, '--output', page]);
  } else {
    execFileSync(coopdyn, ['run', scenario, '--quiet', '--out', out, '--report', page]);
  }
  return { page, summary: JSON.parse(readFileSync(join(out, 'summary.json'), 'utf8')) };
}

// Pixels of PNG screenshots, read back through a 2D canvas in the page: for each, the share of
// its pixels that differ from its most common colour (its background, so 0 is blank); for two,
// also the share of pixels that differ between them.
async function pixelStats(page, ...pngs) {
  return page.evaluate(async (images) => {
    const pixels = [];
    for (const base64 of images) {
      const image = new Image();
      image.src = `data:image/png;base64,${base64}`;
      await image.decode();
      const canvas = document.createElement('canvas');
      canvas.width = image.width;
      canvas.height = image.height;
      const context = canvas.getContext('2d');
      context.drawImage(image, 0, 0);
      pixels.push(context.getImageData(0, 0, image.width, image.height).data);
    }
    const ink = pixels.map((data) => {
      const counts = new Map();
      for (let k = 0; k < data.length; k += 4) {
        const colour = (data[k] << 16) | (data[k + 1] << 8) | data[k + 2];
        counts.set(colour, (counts.get(colour) ?? 0) + 1);
      }
      return 1 - Math.max(...counts.values()) / (data.length / 4);
    });
    let differing = 0;
    if (pixels.length === 2) {
      const [p, q] = pixels;
      for (let k = 0; k < p.length; k += 4) {
        if (p[k] !== q[k] || p[k + 1] !== q[k + 1] || p[k + 2] !== q[k + 2]) ++differing;
      }
      differing /= p.length / 4;
    }
    return { ink, differing };
  }, pngs.map((png) => png.toString('base64')));
}

for (const example of kExamples) {
  test(`the report of ${example.file}${example.replace ? ' (URDF arms)' : ''} (${example.kind})`, async () => {
    const { page: file, summary } = makeReport(example);
    assert.ok(statSync(file).size < 5 * 1024 * 1024, 'a report stays under 5 MB');
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    const errors = [];
    page.on('console', (message) => { if (message.type() === 'error') errors.push(message.text()); });
    page.on('pageerror', (error) => errors.push(error.message));
    page.on('request', (request) => {
      if (!request.url().startsWith('file:') && !request.url().startsWith('data:')) errors.push(`requested ${request.url()}`);
    });
    await page.goto(`file://${file}`);
    await page.waitForSelector('body[data-ready=true]', { timeout: 30000 });
    assert.deepEqual(errors, [], 'no console error, no request beyond the file');

    // The page names the scenario and the version, and shows the summary's numbers as they are.
    assert.equal(await page.locator('header h1').textContent(), summary.scenario);
    assert.match(await page.locator('header .subtitle').textContent(), /coopdyn \d+\.\d+\.\d+/);
    const shown = await page.locator(`#summary tr[data-key="${example.key}"] td.value`).textContent();
    assert.equal(Number(shown), summary[example.key], `${example.key} on the page`);

    // Every plot drawn: a title, axis labels with units, a legend, ink on its canvas.
    const plots = page.locator('figure.plot');
    assert.equal(await plots.count(), example.plots, 'the plots of this kind of run');
    for (const id of example.showing) assert.equal(await page.locator(`figure.plot[data-plot="${id}"]`).count(), 1, `plot ${id}`);
    for (let k = 0; k < await plots.count(); ++k) {
      const plot = plots.nth(k);
      assert.ok((await plot.locator('.u-title').textContent()).length > 0);
      assert.ok(await plot.locator('.u-legend').count() === 1);
      assert.ok(await plot.locator('.u-label').count() >= 2, 'the axes are labelled');
      const [ink] = (await pixelStats(page, await plot.locator('canvas').screenshot())).ink;
      assert.ok(ink > 0.01, `plot ${k} is drawn (${(100 * ink).toFixed(2)} % ink)`);
    }

    // The 3D view is drawn.
    const canvas = page.locator('#scene canvas');
    assert.equal(await canvas.count(), 1, 'a 3D view');
    if (example.bodies) {
      assert.equal(await page.evaluate(() => window.coopdynReport.view.bodies.length), example.bodies, 'the solids drawn');
    }
    const first = await canvas.screenshot();
    assert.ok((await pixelStats(page, first)).ink[0] > 0.02, 'the 3D view is not blank');

    const slider = page.locator('#time-slider');
    if (await slider.count()) {
      // The last frame: the robots have moved, the time read-out and every time plot's marker with them.
      const before = await page.locator('#time-readout').textContent();
      const marked = await page.locator('.uplot[data-marked-time]').first().getAttribute('data-marked-time');
      await slider.fill(await slider.getAttribute('max'));
      const last = await canvas.screenshot();
      const changed = (await pixelStats(page, first, last)).differing;
      assert.ok(changed > 0.001, `the slider moves the 3D view (${(100 * changed).toFixed(2)} % of its pixels change)`);
      assert.notEqual(await page.locator('#time-readout').textContent(), before);
      const now = await page.locator('.uplot[data-marked-time]').first().getAttribute('data-marked-time');
      assert.notEqual(now, marked, 'the plots mark the new time');
      assert.equal(Number(now), summary.duration_s, 'the last frame is the end of the run');
      // Play from the start at 0.1× (the shortest run lasts 20 s so): time runs on by itself, and pause stops it.
      await slider.fill('0');
      await page.locator('#speed').selectOption('0.1');
      await page.locator('#play').click();
      await page.waitForFunction(() => Number(document.getElementById('time-slider').value) > 0, null, { timeout: 10000 });
      await page.locator('#play').click();
      const paused = await slider.inputValue();
      await page.waitForTimeout(300);
      assert.equal(await slider.inputValue(), paused, 'pause stops the playback');
      assert.equal(await page.locator('#play').textContent(), 'Play');
    } else {
      assert.equal(example.kind, 'mobile_lift', 'only the mobile lift, an instant, has no time slider');
    }

    if (screenshots && example.screenshot !== false) {
      mkdirSync(screenshots, { recursive: true });
      if (await slider.count()) {
        await page.locator('#speed').selectOption('1');
        await slider.fill(String(Math.round(Number(await slider.getAttribute('max')) / 2)));
      }
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.screenshot({ path: join(screenshots, `report-${example.kind.replaceAll('_', '-')}.png`) });
    }
    assert.deepEqual(errors, [], 'no console error while in use');
    await page.close();
  });
}
