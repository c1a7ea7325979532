// What the page's tests and its benchmark share: the static server (Python's http.server, as
// the README serves the page), Debian's Chromium driven by Playwright, and the pixels of a
// canvas.
import { spawn } from "node:child_process";
import { once } from "node:events";
import { createInterface } from "node:readline";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";

export const WEB = fileURLToPath(new URL("..", import.meta.url));

// Headless Chromium has no GPU here: WebGL2 comes from ANGLE on SwiftShader, its software
// Vulkan. Chromium picks it by itself, but then logs "GPU stall due to ReadPixels" warnings;
// naming it keeps the console clean, and --enable-unsafe-swiftshader keeps it allowed where a
// Chromium refuses software WebGL by default. The others keep Chromium off the network (which
// this machine refuses) and out of any profile.
export const CHROMIUM_FLAGS = [
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
  "--no-sandbox",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--disable-quic",
  "--no-first-run",
];

export const executablePath = process.env.FRAMES_CHROMIUM ?? "/usr/bin/chromium";

export function launch(extraFlags = []) {
  return chromium.launch({ executablePath, args: [...CHROMIUM_FLAGS, ...extraFlags] });
}

/// Serves web/ on a free loopback port with `python3 -m http.server`; resolves to
/// { url, close }.
export async function serve() {
  const server = spawn("python3", ["-u", "-m", "http.server", "0", "--bind", "127.0.0.1", "--directory", WEB], {
    stdio: ["ignore", "pipe", "pipe"],
  });
  const lines = createInterface({ input: server.stdout });
  const timeout = setTimeout(() => server.kill(), 10_000);
  for await (const line of lines) {
    const m = line.match(/port (\d+)/);
    if (m) {
      clearTimeout(timeout);
      return {
        url: `http://127.0.0.1:${m[1]}/`,
        close: async () => {
          server.kill();
          await once(server, "exit").catch(() => {});
        },
      };
    }
  }
  throw new Error("python3 -m http.server did not say which port it serves");
}

/// Opens the page at `query` and waits for its first frame (or its error message). Every
/// console message and page error is collected in `page.messages`.
export async function open(browser, base, query = "", { viewport = { width: 1200, height: 900 }, init } = {}) {
  const page = await browser.newPage({ viewport });
  page.messages = [];
  page.on("console", (m) => page.messages.push({ type: m.type(), text: m.text() }));
  page.on("pageerror", (e) => page.messages.push({ type: "pageerror", text: String(e) }));
  page.on("requestfailed", (r) => page.messages.push({ type: "requestfailed", text: r.url() }));
  if (init) await page.addInitScript(init);
  await page.goto(base + query);
  await page.waitForFunction(() => window.spincube && (window.spincube.firstFrameMs !== null || window.spincube.error !== null));
  return page;
}

/// The canvas's pixels as the screen shows them: RGBA rows, top first, of its content box
/// (the border left out), from a screenshot.
export async function canvasPixels(page) {
  const box = await page.evaluate(() => {
    const c = document.getElementById("cube");
    const r = c.getBoundingClientRect();
    return { x: r.left + c.clientLeft, y: r.top + c.clientTop, width: c.clientWidth, height: c.clientHeight };
  });
  const png = PNG.sync.read(await page.screenshot({ clip: box }));
  return { width: png.width, height: png.height, rgba: Buffer.from(png.data) };
}

/// The canvas's own pixels, read back through the canvas API (`toDataURL`), as a page's
/// script would read them.
export async function canvasData(page) {
  const url = await page.evaluate(() => document.getElementById("cube").toDataURL("image/png"));
  const png = PNG.sync.read(Buffer.from(url.slice(url.indexOf(",") + 1), "base64"));
  return { width: png.width, height: png.height, rgba: Buffer.from(png.data) };
}

/// The comparison of tests/pixels.rs (the native renderer against Mesa): at most 0.2 % of the
/// pixels may differ by more than 8 levels in a channel (edges, where two rasterisers may
/// disagree), and the mean difference must stay under 0.5 levels. Returns the figures and
/// whether they pass.
export function compare(a, b) {
  if (a.length !== b.length) return { ok: false, why: `sizes differ: ${a.length} and ${b.length} bytes` };
  let far = 0;
  let sum = 0;
  let unequal = 0;
  for (let i = 0; i < a.length; i += 4) {
    let farHere = false;
    let equal = true;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a[i + c] - b[i + c]);
      sum += d;
      if (d > 8) farHere = true;
      if (d !== 0) equal = false;
    }
    sum += Math.abs(a[i + 3] - b[i + 3]);
    if (farHere) far++;
    if (!equal) unequal++;
  }
  const pixels = a.length / 4;
  const fraction = far / pixels;
  const mean = sum / a.length;
  return { ok: fraction <= 0.002 && mean <= 0.5, fraction, mean, unequal, pixels };
}
