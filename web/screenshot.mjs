// The README's picture of the page, docs/web-page.png: the cube at 30°, 45°, 60° drawn with
// the playground's Rx·Ry·Rz preset. Run after web/build.sh: node web/screenshot.mjs
import { fileURLToPath } from "node:url";
import { launch, open, serve } from "./tests/browser.mjs";

const out = fileURLToPath(new URL("../docs/web-page.png", import.meta.url));
const server = await serve();
const browser = await launch();
try {
  const page = await open(browser, server.url, "?angles=30,45,60&paused=1&size=400x400", { viewport: { width: 1100, height: 760 } });
  await page.click("#preset-display");
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await server.close();
}
