// The page's size and speed, as docs/web.md states them: the bundle after gzip, the first
// frame after the page starts loading, and the tick rate while two busy processes load both
// cores. Run after web/build.sh and `npm install --prefix web`:
//   node web/bench.mjs [--loads N] [--seconds S]
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";
import { WEB, launch, open, serve } from "./tests/browser.mjs";

const arg = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const LOADS = arg("--loads", 10);
const SECONDS = arg("--seconds", 10);
const SPIN = !process.argv.includes("--no-spin");

const files = ["pkg/spincube_bg.wasm", "pkg/spincube.js", "app.js", "index.html", "style.css"];
let total = 0;
console.log("## Bundle (gzip -9)\n");
console.log("| file | bytes | gzipped |\n|---|---:|---:|");
for (const f of files) {
  const data = readFileSync(join(WEB, f));
  const gz = gzipSync(data, { level: 9 }).length;
  total += gz;
  console.log(`| ${f} | ${data.length} | ${gz} |`);
}
console.log(`| everything the page loads | | ${total} |\n`);

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const server = await serve();
const browser = await launch();
try {
  const fromStart = [];
  const fromLoad = [];
  for (let i = 0; i < LOADS; i++) {
    const context = await browser.newContext();
    const page = await open(context, server.url, "?angles=30,45,60");
    await page.waitForFunction(() => performance.getEntriesByType("navigation")[0].loadEventEnd > 0);
    const [first, load] = await page.evaluate(() => [window.spincube.firstFrameMs, performance.getEntriesByType("navigation")[0].loadEventEnd]);
    fromStart.push(first);
    fromLoad.push(first - load);
    await context.close();
  }
  const range = (xs) => `median ${median(xs).toFixed(0)}, min ${Math.min(...xs).toFixed(0)}, max ${Math.max(...xs).toFixed(0)}`;
  console.log(`## First frame (${LOADS} loads, each in a fresh context), ms\n`);
  console.log(`after navigation start: ${range(fromStart)}; after the load event: ${range(fromLoad)}\n`);

  for (const loaded of SPIN ? [false, true] : []) {
    const hogs = loaded ? [0, 1].map(() => spawn(process.execPath, ["-e", "for(;;){}"], { stdio: "ignore" })) : [];
    try {
      const page = await open(browser, server.url, "?axis=y");
      await page.waitForTimeout(1000);
      const sample = () => page.evaluate(() => ({ t: performance.now(), ticks: window.spincube.ticks(), frames: window.spincube.frames }));
      const a = await sample();
      await page.waitForTimeout(SECONDS * 1000);
      const b = await sample();
      const seconds = (b.t - a.t) / 1e3;
      const tps = (b.ticks - a.ticks) / seconds;
      const fps = (b.frames - a.frames) / seconds;
      console.log(
        `## Spin ${loaded ? "with both cores busy (two busy-looping processes added)" : "with no load added"}: ` +
          `${tps.toFixed(2)} ticks/s (60 asked, ${((tps / 60) * 100).toFixed(1)} %), ${(2 * tps).toFixed(1)}°/s, ${fps.toFixed(1)} frames/s, over ${seconds.toFixed(1)} s\n`,
      );
      await page.close();
    } finally {
      for (const h of hogs) h.kill();
    }
  }
} finally {
  await browser.close();
  await server.close();
}
