// The page in headless Chromium (run by crates/spincube/tests/browser.rs, which builds the
// module first and says where the native programs are): it loads cleanly, draws what the
// native renderer draws, follows the mouse and the keys, and its playground prints what
// `frames gl` prints.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { after, before, describe, test } from "node:test";
import { canvasData, canvasPixels, compare, launch, open, serve } from "./browser.mjs";

const SPINCUBE = process.env.SPINCUBE_BIN;
const FRAMES = process.env.FRAMES_BIN;

let server;
let browser;
before(async () => {
  assert.ok(SPINCUBE && FRAMES, "SPINCUBE_BIN and FRAMES_BIN must name the native spincube and frames programs");
  server = await serve();
  browser = await launch();
});
after(async () => {
  await browser?.close();
  await server?.close();
});

/// The native offscreen render (`spincube --headless --raw`) of the same angles and size.
function native(angles, [w, h]) {
  return execFileSync(SPINCUBE, ["--headless", "--raw", "--size", `${w}x${h}`, "--angles", angles.join(",")], {
    maxBuffer: 1 << 28,
  });
}

function framesGl(script) {
  return execFileSync(FRAMES, ["gl"], { input: script }).toString();
}

const errors = (page) => page.messages.filter((m) => m.type === "error" || m.type === "pageerror" || m.type === "requestfailed");

describe("loading", () => {
  test("the page loads without console errors and draws a first frame", async () => {
    const page = await open(browser, server.url);
    const state = await page.evaluate(() => window.spincube);
    assert.equal(state.error, null);
    assert.ok(state.firstFrameMs > 0);
    await page.waitForTimeout(300);
    assert.deepEqual(errors(page), []);
    assert.match(await page.textContent("#status"), /^axis z · θ = /);
    await page.close();
  });

  test("a fixed picture matches the native --headless render of the same angles and size", async () => {
    for (const [angles, size] of [
      [[30, 45, 60], [500, 500]],
      [[10, 200, 33], [320, 240]],
    ]) {
      const page = await open(browser, server.url, `?angles=${angles}&paused=1&size=${size.join("x")}`);
      const shown = await canvasPixels(page);
      assert.deepEqual([shown.width, shown.height], size);
      const result = compare(shown.rgba, native(angles, size));
      assert.ok(result.ok, `${angles} at ${size}: ${JSON.stringify(result)}`);
      console.log(`${angles} at ${size.join("x")}: ${result.unequal} of ${result.pixels} pixels not identical, mean difference ${result.mean.toFixed(3)}`);
      // The canvas reads back as the screen shows it, frames after it was drawn.
      const data = await canvasData(page);
      assert.equal(compare(data.rgba, shown.rgba).unequal, 0, "toDataURL differs from the screen");
      // The comparison can fail: other angles are far from this picture.
      const other = compare(shown.rgba, native([angles[0] + 10, angles[1], angles[2]], size));
      assert.ok(!other.ok, `a picture 10° off passed: ${JSON.stringify(other)}`);
      assert.deepEqual(errors(page), []);
      await page.close();
    }
  });

  test("without WebGL2 the page says so instead of showing a blank canvas", async () => {
    const page = await open(browser, server.url, "", {
      init: () => {
        const get = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
          return kind === "webgl2" ? null : get.call(this, kind, ...rest);
        };
      },
    });
    assert.ok(await page.isVisible("#message"));
    assert.match(await page.textContent("#message"), /no WebGL2 context/);
    assert.ok(await page.isHidden("#cube"));
    await page.close();
  });

  test("the largest size draws into whatever drawing buffer the browser gives", async () => {
    const page = await open(browser, server.url, "?size=8192x8192&paused=1&angles=30,45,60");
    const state = await page.evaluate(() => window.spincube);
    assert.equal(state.error, null);
    const buffer = await page.evaluate(() => {
      const gl = document.getElementById("cube").getContext("webgl2");
      return [gl.drawingBufferWidth, gl.drawingBufferHeight];
    });
    console.log(`8192x8192 asked: a drawing buffer of ${buffer.join("x")}`);
    assert.deepEqual(errors(page), []);
    await page.close();
  });

  test("a bad address parameter is named on the page", async () => {
    const page = await open(browser, server.url, "?angles=1,2&paused=1");
    assert.match(await page.textContent("#message"), /angles: .*three numbers/);
    const other = await open(browser, server.url, "?spin=fast");
    assert.match(await other.textContent("#message"), /unknown parameter "spin"/);
    await page.close();
    await other.close();
  });
});

describe("interaction", () => {
  test("the three mouse buttons choose the axis, and the context menu stays shut", async () => {
    const page = await open(browser, server.url, "?paused=1");
    await page.evaluate(() => {
      window.menus = [];
      document.getElementById("cube").addEventListener("contextmenu", (e) => window.menus.push(e.defaultPrevented));
    });
    for (const [button, axis] of [["left", "x"], ["middle", "y"], ["right", "z"], ["left", "x"]]) {
      await page.click("#cube", { button });
      assert.equal(await page.getAttribute("#status", "data-axis"), axis, `${button} button`);
      assert.match(await page.textContent("#status"), new RegExp(`^axis ${axis} `));
    }
    assert.deepEqual(await page.evaluate(() => window.menus), [true]);
    assert.deepEqual(errors(page), []);
    await page.close();
  });

  test("keys x, y, z, space and r", async () => {
    const page = await open(browser, server.url, "?angles=10,20,30&paused=1");
    await page.locator("#cube").focus().catch(() => {});
    await page.click("body", { position: { x: 5, y: 5 } });
    for (const [key, axis] of [["y", "y"], ["x", "x"], ["z", "z"]]) {
      await page.keyboard.press(key);
      assert.equal(await page.getAttribute("#status", "data-axis"), axis);
    }
    assert.match(await page.textContent("#status"), /paused/);
    await page.keyboard.press(" ");
    await page.waitForTimeout(200);
    assert.doesNotMatch(await page.textContent("#status"), /paused/);
    const spinning = await page.evaluate(() => window.spincube);
    assert.equal(spinning.error, null);
    await page.keyboard.press(" ");
    await page.keyboard.press("r");
    assert.match(await page.textContent("#status"), /θ = \(0°, 0°, 0°\) · paused/);
    // Typing in the playground is not for the cube: its x, y, space and r stay in the text.
    await page.keyboard.press("y");
    await page.fill("#script", "");
    await page.locator("#script").pressSequentially("rotate 9 x y z ");
    assert.equal(await page.inputValue("#script"), "rotate 9 x y z ");
    assert.equal(await page.getAttribute("#status", "data-axis"), "y");
    assert.match(await page.textContent("#status"), /paused/);
    await page.close();
  });

  test("the picture changes while spinning, and the angle grows 2° a tick", async () => {
    const page = await open(browser, server.url, "?angles=30,45,60");
    const first = await canvasPixels(page);
    await page.waitForTimeout(400);
    const second = await canvasPixels(page);
    assert.ok(!compare(first.rgba, second.rgba).ok, "the picture did not change in 400 ms");
    const text = await page.textContent("#status");
    const z = Number(text.match(/θ = \(30°, 45°, (\d+)°\)/)?.[1]);
    assert.ok(z % 2 === 0 && z !== 60, `θz = ${z} after spinning about z from 60: ${text}`);
    await page.close();
  });
});

describe("playground", () => {
  test("the output of each preset is byte for byte what frames gl prints", async () => {
    const page = await open(browser, server.url, "?angles=30,45,60&paused=1");
    for (const preset of ["#preset-lecture", "#preset-display", "#preset-alignment"]) {
      await page.click(preset);
      const script = await page.inputValue("#script");
      const shown = await page.textContent("#output");
      assert.equal(shown, framesGl(script), preset);
      assert.ok(shown.startsWith("M modelview "), shown);
      assert.ok(await page.isHidden("#script-error"));
    }
    // The display preset holds the cube's angles, so it draws the same picture as the spin.
    await page.click("#preset-display");
    assert.match(await page.inputValue("#script"), /rotate 30 1 0 0\nrotate 45 0 1 0\nrotate 60 0 0 1/);
    const applied = await canvasPixels(page);
    assert.match(await page.textContent("#status"), /playground/);
    await page.click("#spin");
    const spun = await canvasPixels(page);
    assert.ok(compare(applied.rgba, spun.rgba).unequal === 0, "the display preset draws another picture");
    assert.deepEqual(errors(page), []);
    await page.close();
  });

  test("steps show each matrix row by row, and the GL error a call raised", async () => {
    const page = await open(browser, server.url, "?paused=1");
    await page.fill("#script", "translate 4 5 6\npop\nprint\n");
    await page.click("#run");
    const steps = await page.$$eval("#steps li", (lis) => lis.map((li) => ({ line: li.value, text: li.textContent })));
    assert.equal(steps.length, 3);
    assert.deepEqual(steps.map((s) => s.line), [1, 2, 3]);
    assert.match(steps[0].text, /1\.0000\s+0\.0000\s+0\.0000\s+4\.0000/);
    assert.match(steps[1].text, /GL_STACK_UNDERFLOW/);
    assert.equal(await page.textContent("#output"), framesGl("translate 4 5 6\npop\nprint\n"));
    await page.close();
  });

  test("a bad line shows its number and leaves the cube as it was", async () => {
    const page = await open(browser, server.url, "?angles=30,45,60&paused=1");
    await page.click("#preset-lecture");
    const before = await canvasPixels(page);
    await page.fill("#script", "identity\nrotate 30 1 0 0\nrotate 45\nscale 2 2 2\n");
    await page.click("#run");
    assert.ok(await page.isVisible("#script-error"));
    const message = await page.textContent("#script-error");
    assert.match(message, /^line 3: wrong number of arguments: rotate 45/);
    const after = await canvasPixels(page);
    assert.equal(compare(before.rgba, after.rgba).unequal, 0, "the cube changed after a bad script");
    // What ran before the bad line is shown, as frames gl prints it before its error.
    assert.equal(await page.locator("#steps li").count(), 2);
    // The bad line is selected in the script.
    const selected = await page.evaluate(() => {
      const s = document.getElementById("script");
      return s.value.slice(s.selectionStart, s.selectionEnd);
    });
    assert.equal(selected, "rotate 45");
    assert.deepEqual(errors(page), []);
    await page.close();
  });
});
