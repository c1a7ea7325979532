// The page's glue: loads the WebAssembly module (web/build.sh makes pkg/), forwards the
// canvas's mouse buttons, the keys and the animation frames to the Rust cube, and shows what
// it reports. The computing and the drawing are all Rust (crates/spincube/src/web.rs).
import init, { Cube, run_playground, preset_lecture, preset_display, preset_alignment } from "./pkg/spincube.js";

const $ = (id) => document.getElementById(id);
const canvas = $("cube");
const status = $("status");
// For the tests and the benchmark: when the first frame was drawn, and any failure.
const state = (window.spincube = { firstFrameMs: null, error: null, frames: 0, ticks: () => 0 });

function fail(text) {
  state.error = text;
  const message = $("message");
  message.textContent = text;
  message.hidden = false;
  canvas.hidden = true;
  status.textContent = "";
}

async function main() {
  try {
    await init();
  } catch (e) {
    fail(`The page's WebAssembly module did not load: ${e}. Build it with web/build.sh.`);
    return;
  }
  let cube;
  try {
    cube = new Cube(canvas, location.search);
  } catch (e) {
    fail(e.message ?? String(e));
    return;
  }

  state.ticks = () => cube.ticks();
  let shown = "";
  function report() {
    const [a, b, c] = cube.angles();
    let text = `axis ${cube.axis()} · θ = (${a}°, ${b}°, ${c}°)`;
    if (cube.paused()) text += " · paused";
    if (cube.shows_playground()) text += "\nshowing the playground's model-view matrix (click the cube or press a key to spin again)";
    if (text !== shown) {
      status.textContent = text;
      status.dataset.axis = cube.axis();
      shown = text;
    }
  }

  function frame(now) {
    cube.frame(now);
    state.frames++;
    if (state.firstFrameMs === null) state.firstFrameMs = performance.now();
    report();
    requestAnimationFrame(frame);
  }
  // The first frame now, the next ones with the display.
  frame(performance.now());

  // The lecture's mouse callback: a button going down chooses the axis. The default actions
  // (the context menu, the middle button's scrolling) are kept off the canvas.
  canvas.addEventListener("mousedown", (e) => {
    e.preventDefault();
    cube.mouse_down(e.button);
    report();
  });
  canvas.addEventListener("contextmenu", (e) => e.preventDefault());
  canvas.addEventListener("auxclick", (e) => e.preventDefault());
  document.addEventListener("keydown", (e) => {
    // Keys typed into the playground, or shortcuts, are not the cube's.
    const typing = e.target instanceof Element && e.target.closest("textarea, input, button, select");
    if (typing || e.ctrlKey || e.metaKey || e.altKey) return;
    if (cube.key(e.key)) {
      e.preventDefault();
      report();
    }
  });

  // The playground.
  const script = $("script");
  function run() {
    const result = run_playground(script.value);
    $("output").textContent = result.output();
    const steps = $("steps");
    steps.replaceChildren();
    for (let i = 0; i < result.steps(); i++) {
      const li = document.createElement("li");
      li.value = result.step_line(i);
      const source = document.createElement("code");
      source.textContent = result.step_source(i).trim();
      li.append(source, ` → ${result.step_mode(i)}`);
      const error = result.step_error(i);
      if (error) {
        const e = document.createElement("span");
        e.className = "gl-error";
        e.textContent = ` · ${error}`;
        li.append(e);
      }
      const matrix = document.createElement("pre");
      matrix.textContent = result.step_matrix(i);
      li.append(matrix);
      const printed = result.step_printed(i);
      if (printed) {
        const p = document.createElement("pre");
        p.className = "printed";
        p.textContent = printed;
        li.append(p);
      }
      steps.append(li);
    }
    const bad = $("script-error");
    const failure = result.failure();
    bad.hidden = !failure;
    bad.textContent = failure ? `${failure}\nThe script stopped at line ${result.failure_line()}; the cube is as it was.` : "";
    if (failure) {
      // Select the bad line in the script.
      const lines = script.value.split("\n");
      const n = result.failure_line() - 1;
      const start = lines.slice(0, n).reduce((sum, l) => sum + l.length + 1, 0);
      script.setSelectionRange(start, start + (lines[n] ?? "").length);
    }
    cube.apply(result);
    result.free();
    report();
  }
  const load = (text) => {
    script.value = text;
    run();
  };
  $("run").addEventListener("click", run);
  $("spin").addEventListener("click", () => {
    cube.spin_again();
    report();
  });
  $("preset-lecture").addEventListener("click", () => load(preset_lecture()));
  $("preset-display").addEventListener("click", () => load(preset_display(cube)));
  $("preset-alignment").addEventListener("click", () => load(preset_alignment()));
  script.value = preset_lecture();
}

main();
