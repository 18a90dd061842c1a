// Opens tools/web/viewer.html in headless Chromium against a running `vnect run --websocket PORT`
// and checks what a user would see: the page connects, receives pose lines, logs no error, and
// draws an upright, person-sized skeleton, and the grey mannequin in the same pose to its right.
// MODES is a comma-separated list, or - for none:
// * floor: also waits for a pose line whose floor is known and checks that the floor grid is
//   drawn under the skeleton: its rows span the skeleton's lowest row (the feet stand on it);
// * vrm (after floor; VIEWER_HTML an http:// URL of the page with &vrm=… in it): also waits for the
//   page to show that VRM avatar, and the mannequin check looks at it;
// * hands: also checks that fitted fingers are drawn (the hand colour, both hands);
// * people (a several-people stream, --max-people above 1): instead of the one-person checks, every
//   person the status lists is drawn upright and person-sized in their own colour, side by side.
// With REPLAY.jsonl, the page's WebSocket is answered by Playwright with that file's pose lines
// (30 a second) instead of a running server.
// Usage: node check_viewer.mjs VIEWER_HTML PORT MIN_FRAMES [MODES [REPLAY.jsonl]]   (env CHROMIUM:
// the browser binary, default /usr/bin/chromium; env SCREENSHOT: also save what the page shows
// there, a .png). Exit 0 = all checks hold; 1 = a check failed (the reason on stderr).
import { chromium } from 'playwright-core';
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

const [viewerPath, port, minFramesArg, modesArg, replayFile] = process.argv.slice(2);
const modes = new Set((modesArg || '-').split(','));
const wantFloor = modes.has('floor');
const wantVrm = modes.has('vrm');
const wantHands = modes.has('hands');
const wantPeople = modes.has('people');
if (!viewerPath || !port || !minFramesArg) {
  console.error('usage: node check_viewer.mjs VIEWER_HTML PORT MIN_FRAMES');
  process.exit(2);
}
const minFrames = Number(minFramesArg);
// The viewer's bone colour (#4cf) and the share of the window's height a standing person of
// about 1.7 m fills at its scale (2.4 m per window height): about 0.7; 0.4 allows bent poses.
const BONE_RGB = [0x44, 0xcc, 0xff];
const FLOOR_RGB = [0x33, 0xaa, 0x66];  // viewer.html's FLOOR_COLOUR.
// Floor pixels expected at least: 9 + 9 grid lines 2 px wide, most of them hundreds of px long.
const MIN_FLOOR_PIXELS = 2000;
const MIN_HEIGHT_FRACTION = 0.4;
// The mannequin: grey pixels (channels within 20 of each other, brighter than 90: viewer.html's
// MANNEQUIN_RGB shaded 0.7..1), below the status line; its bones are 10 to 50 px wide here.
const MIN_MANNEQUIN_PIXELS = 3000;
const STATUS_ROWS = 30;
const HAND_RGB = [0xff, 0x44, 0xcc];  // viewer.html's HAND_COLOUR.
// Hand pixels expected at least: two hands of 25 lines 2 px wide, a few px long each at a full
// body's scale (the shared video's fit: 125).
const MIN_HAND_PIXELS = 60;
// viewer.html's PERSON_COLOURS, by id; several people are drawn smaller (they share the window),
// so a person need span only a quarter of its height.
const PERSON_RGB = [[0x28, 0xa0, 0xff], [0xff, 0xc8, 0x28], [0xe6, 0x50, 0xe6], [0x50, 0xe6, 0x50],
                    [0xff, 0x3c, 0x3c], [0x5a, 0xff, 0xff]];
const MIN_PERSON_HEIGHT_FRACTION = 0.25;
const MIN_PERSON_PIXELS = 300;

// One person: an upright, person-sized skeleton, the mannequin to its right, and what MODES ask.
async function checkOnePerson(status, scan) {
  const drawing = await scan(BONE_RGB);
  const fraction = drawing.count ? (drawing.bottom - drawing.top) / drawing.height : 0;
  console.log(`status "${status}"; ${drawing.count} bone pixels spanning rows ` +
              `${drawing.top}..${drawing.bottom} (${(100 * fraction).toFixed(0)}% of the height)`);
  const mannequin = await scan(null, STATUS_ROWS);
  const mannequinFraction = mannequin.count ? (mannequin.bottom - mannequin.top) / mannequin.height : 0;
  console.log(`mannequin: ${mannequin.count} grey pixels spanning rows ${mannequin.top}..` +
              `${mannequin.bottom}, mean column ${mannequin.column.toFixed(0)} (the skeleton's ` +
              `${drawing.column.toFixed(0)})`);
  if (mannequin.count < MIN_MANNEQUIN_PIXELS || mannequinFraction < MIN_HEIGHT_FRACTION ||
      !(mannequin.column > drawing.column)) {
    problems.push(`no person-sized mannequin right of the skeleton: ${mannequin.count} pixels over ` +
                  `${(100 * mannequinFraction).toFixed(0)}% of the height, mean column ${mannequin.column}`);
  }
  if (!/\(tracked\)/.test(status)) problems.push(`status does not show a tracked frame: "${status}"`);
  if (wantFloor) {
    const floor = await scan(FLOOR_RGB);
    console.log(`floor: ${floor.count} grid pixels spanning rows ${floor.top}..${floor.bottom}`);
    if (!/floor (estimated|given)/.test(status)) problems.push(`no floor in the status: "${status}"`);
    if (floor.count < MIN_FLOOR_PIXELS) {
      problems.push(`${floor.count} floor grid pixels, expected at least ${MIN_FLOOR_PIXELS}`);
    } else if (drawing.bottom < floor.top || drawing.bottom > floor.bottom) {
      problems.push(`the skeleton's lowest row ${drawing.bottom} is not on the floor grid ` +
                    `(rows ${floor.top}..${floor.bottom})`);
    }
  }
  if (wantHands) {
    const hands = await scan(HAND_RGB);
    console.log(`hands: ${hands.count} finger pixels spanning rows ${hands.top}..${hands.bottom}`);
    if (hands.count < MIN_HAND_PIXELS) {
      problems.push(`${hands.count} finger pixels, expected at least ${MIN_HAND_PIXELS}`);
    }
  }
  if (fraction < MIN_HEIGHT_FRACTION) {
    problems.push(`the skeleton spans ${(100 * fraction).toFixed(0)}% of the height, ` +
                  `expected at least ${100 * MIN_HEIGHT_FRACTION}%`);
  }
}
// Several people: the status "frame F: N in view (ids)" and, for each id, its colour's pixels.
async function checkPeople(status, scan) {
  const listed = status.match(/: (\d+) in view \(([\d, ]*)\)/);
  if (!listed) {
    problems.push(`status does not list the people in view: "${status}"`);
    return;
  }
  const ids = listed[2].split(',').map(Number);
  if (ids.length < 2) problems.push(`expected several people in view, the status says "${status}"`);
  const columns = [];
  for (const id of ids) {
    const person = await scan(PERSON_RGB[id % PERSON_RGB.length]);
    const fraction = person.count ? (person.bottom - person.top) / person.height : 0;
    console.log(`person ${id}: ${person.count} pixels spanning rows ${person.top}..${person.bottom} ` +
                `(${(100 * fraction).toFixed(0)}% of the height), mean column ${person.column.toFixed(0)}`);
    if (person.count < MIN_PERSON_PIXELS || fraction < MIN_PERSON_HEIGHT_FRACTION) {
      problems.push(`person ${id} is not drawn person-sized: ${person.count} pixels over ` +
                    `${(100 * fraction).toFixed(0)}% of the height`);
    }
    columns.push(person.column);
  }
  const sorted = [...columns].sort((a, b) => a - b);
  for (let k = 1; k < sorted.length; ++k) {
    if (sorted[k] - sorted[k - 1] < 20) problems.push(`people drawn on top of each other: columns ${columns}`);
  }
}

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--allow-file-access-from-files', '--use-angle=swiftshader',
         '--enable-unsafe-swiftshader'],
});
const problems = [];
try {
  const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
  page.on('console', message => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
  });
  page.on('pageerror', error => problems.push(`page error: ${error.message}`));
  if (replayFile) {
    const lines = readFileSync(replayFile, 'utf8').split('\n').filter(Boolean);
    await page.routeWebSocket(/.*/, ws => {
      let next = 0;
      const timer = setInterval(() => {
        if (next < lines.length) ws.send(lines[next++]); else clearInterval(timer);
      }, 33);
    });
  }
  const pageUrl = /^https?:/.test(viewerPath) ? new URL(viewerPath) : pathToFileURL(viewerPath);
  pageUrl.searchParams.set('port', port);
  const url = pageUrl.href;
  await page.goto(url);
  await page.waitForFunction(
    n => /^vnect: (\d+) frames$/.test(document.title) &&
         Number(document.title.match(/(\d+)/)[1]) >= n,
    minFrames, { timeout: 60000 });
  if (wantFloor) {
    await page.waitForFunction(
        () => /floor (estimated|given)/.test(document.getElementById('status').textContent),
        null, { timeout: 60000 });
  }
  if (wantVrm) {
    await page.waitForFunction(() => document.body.dataset.avatar === 'vrm', null, { timeout: 60000 });
  }
  const status = await page.textContent('#status');
  // Two animation frames, so the canvas shows the latest pose.
  await page.evaluate(() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r))));
  // The pixels of one colour (rgb), or the mannequin's greys (rgb null): their count, rows and mean column.
  const scan = (rgb, firstRow = 0) => page.evaluate(([rgb, firstRow]) => {
    // The drawing with the VRM avatar's WebGL canvas (when there is one) over it, as seen.
    const view = document.getElementById('view');
    const canvas = document.createElement('canvas');
    [canvas.width, canvas.height] = [view.width, view.height];
    const context = canvas.getContext('2d');
    context.drawImage(view, 0, 0);
    const avatar = document.getElementById('avatar');
    if (avatar && avatar.width > 0) context.drawImage(avatar, 0, 0, view.width, view.height);
    const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
    let count = 0, top = canvas.height, bottom = -1, columns = 0;
    for (let i = 4 * firstRow * canvas.width; i < pixels.length; i += 4) {
      const [r, g, b] = [pixels[i], pixels[i + 1], pixels[i + 2]];
      const match = rgb
        ? Math.abs(r - rgb[0]) + Math.abs(g - rgb[1]) + Math.abs(b - rgb[2]) < 30
        : Math.max(r, g, b) - Math.min(r, g, b) < 20 && Math.min(r, g, b) > 90;
      if (match) {
        ++count;
        const y = Math.floor(i / 4 / canvas.width);
        top = Math.min(top, y);
        bottom = Math.max(bottom, y);
        columns += (i / 4) % canvas.width;
      }
    }
    return { count, top, bottom, height: canvas.height, column: count ? columns / count : -1 };
  }, [rgb, firstRow]);
  if (process.env.SCREENSHOT) await page.screenshot({ path: process.env.SCREENSHOT });
  await (wantPeople ? checkPeople : checkOnePerson)(status, scan);
} catch (error) {
  problems.push(String(error));
} finally {
  await browser.close();
}
for (const problem of problems) console.error(problem);
process.exit(problems.length ? 1 : 0);
