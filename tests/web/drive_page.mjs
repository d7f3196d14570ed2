// Drives a page of `fxplorer export` in Debian's headless Chromium through the DevTools protocol
// over a pipe (--remote-debugging-pipe: NUL-separated JSON on fds 3 and 4), so no npm package and
// no port are needed. Used by tests/web/test_web_page.cpp.
//
//   node drive_page.mjs PAGE.html OUT_DIR SAMPLES [STEP...]
//
// Loads file://PAGE.html#samples=SAMPLES&..., waits until the page has shown SAMPLES samples and
// screenshots the canvas to OUT_DIR/0.png. Each STEP then changes the page the way a user does and
// screenshots again (OUT_DIR/1.png, ...):
//   set:node.param:component:value   sets that slider and fires its input event
//   drag:dx:dy                       drags the mouse across the canvas (orbit)
//   wheel:dy                         turns the wheel over the canvas (zoom)
//   load:OPTIONS                     loads the page again with #samples=SAMPLES&OPTIONS
//                                    (e.g. load:format=8bit), in the same browser
//   page                             screenshots the whole page (canvas and sliders) instead
// One browser serves every step: its start is most of the time a run takes.
// Prints one JSON line: {"formats": [the target format of each shot], "shots": n}. Exit 1 with the
// page's error.
//
//   node drive_page.mjs --pages LIST.txt SAMPLES
//
// Loads every page named in LIST.txt (one path a line) in one browser, FX_WEB_JOBS tabs at a time
// (default half the cores), each until it has shown SAMPLES samples or failed, and prints one JSON line per page: {"page", "ok", "error"
// (the page's status line, a script exception or a time-out), "samples", "format", "ms"}. Exit 0
// when every page drew, 1 otherwise.
import { spawn } from "node:child_process";
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { cpus, tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";

const pagesMode = process.argv[2] === "--pages";
const [page, outDir, samplesText, ...stepArgs] = pagesMode
  ? [process.argv[3], null, process.argv[4]] : process.argv.slice(2);
if (!page || (!outDir && !pagesMode) || !samplesText) {
  console.error("usage: node drive_page.mjs PAGE.html OUT_DIR SAMPLES [STEP...]");
  process.exit(2);
}
const samples = Number(samplesText);
const steps = stepArgs;
const profile = mkdtempSync(join(tmpdir(), "fx-chromium-"));
const chromium = process.env.FX_CHROMIUM || "/usr/bin/chromium";
const browser = spawn(
  chromium,
  ["--headless", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox",
   "--remote-debugging-pipe", "--no-first-run", "--no-default-browser-check", "--disable-extensions",
   "--hide-scrollbars", "--mute-audio", "--disable-background-timer-throttling",
   "--disable-renderer-backgrounding", "--disable-backgrounding-occluded-windows", `--user-data-dir=${profile}`, "--window-size=1024,1024", "about:blank"],
  // Its own process group: the renderer, GPU and crashpad children outlive a kill of the browser
  // alone and keep writing into the profile, so the end kills the whole group.
  { stdio: ["ignore", "ignore", "pipe", "pipe", "pipe"], detached: true });
let stderr = "";
browser.stderr.on("data", (d) => { stderr += d; });

let nextId = 1;
const exceptions = new Map();  // sessionId -> Runtime.exceptionThrown texts of its current page (--pages)
const pending = new Map();
let buffer = Buffer.alloc(0);
browser.stdio[4].on("data", (chunk) => {
  buffer = Buffer.concat([buffer, chunk]);
  for (let end = buffer.indexOf(0); end >= 0; end = buffer.indexOf(0)) {
    const message = JSON.parse(buffer.subarray(0, end).toString("utf8"));
    buffer = buffer.subarray(end + 1);
    const waiter = message.id && pending.get(message.id);
    if (!waiter) {
      if (message.method === "Runtime.exceptionThrown") {
        const details = message.params.exceptionDetails;
        exceptions.get(message.sessionId)?.push(details.exception?.description || details.text);
        if (!pagesMode) console.error("page exception:", JSON.stringify(details));
      }
      continue;
    }
    pending.delete(message.id);
    message.error ? waiter.reject(new Error(JSON.stringify(message.error))) : waiter.resolve(message.result);
  }
});
function send(method, params = {}, sessionId) {
  const id = nextId++;
  const message = { id, method, params };
  if (sessionId) message.sessionId = sessionId;
  browser.stdio[3].write(JSON.stringify(message) + "\0");
  return new Promise((resolve, reject) => pending.set(id, { resolve, reject }));
}

let exitCode = 0;
try {
  const { targetInfos } = await send("Target.getTargets");
  const target = targetInfos.find((t) => t.type === "page");
  const { sessionId } = await send("Target.attachToTarget", { targetId: target.targetId, flatten: true });
  const call = (method, params) => send(method, params, sessionId);
  await call("Runtime.enable");
  await call("Page.enable");
  await call("Emulation.setDeviceMetricsOverride", { width: 1024, height: 1024, deviceScaleFactor: 1, mobile: false });
  const evaluate = async (expression) => {
    const r = await call("Runtime.evaluate", { expression, awaitPromise: true, returnByValue: true });
    if (r.exceptionDetails) throw new Error(r.exceptionDetails.exception?.description || r.exceptionDetails.text);
    return r.result.value;
  };
  if (pagesMode) exitCode = await drivePages();
  else await driveSteps(call, evaluate);
} catch (e) {
  console.error("drive_page:", e.message);
  if (stderr) console.error(stderr.split("\n").slice(-5).join("\n"));
  exitCode = 1;
} finally {
  const exited = browser.exitCode !== null || browser.signalCode !== null;
  const exit = exited ? Promise.resolve() : new Promise((r) => browser.once("exit", r));
  try {
    process.kill(-browser.pid, "SIGKILL");
  } catch {
    browser.kill("SIGKILL");  // the group is gone already
  }
  await exit;
  // A child may still be closing a file in the profile for a moment after the kill: retry, and a
  // profile left in /tmp is not a failure of the page.
  try {
    rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
  } catch (e) {
    console.error("drive_page: left the profile " + profile + ": " + e.code);
  }
}
process.exit(exitCode);

// The steps of one page (see the top), a screenshot after each.
async function driveSteps(call, evaluate) {
  let rect = null;
  const load = async (options) => {
    const url = pathToFileURL(resolve(page)).href + "#" + ["samples=" + samples, ...options].join("&");
    await call("Page.navigate", { url });
    // The page's script defines window.fxplorerPage of the new document; wait for it.
    await evaluate(`new Promise((ok, no) => { const t0 = Date.now(); (function poll() {
        if (window.fxplorerPage && location.href === ${JSON.stringify(url)}) ok();
        else if (Date.now() - t0 > 30000) no(new Error("no fxplorerPage"));
        else setTimeout(poll, 20); })(); })`);
    rect = await evaluate(`(() => { const r = document.getElementById("fx-canvas").getBoundingClientRect();
        return { x: r.left, y: r.top, width: r.width, height: r.height }; })()`);
  };
  await load([]);
  const shot = async (index, whole = false) => {
    await evaluate(`fxplorerPage.whenSamples(${samples})`);
    const clip = whole ? await evaluate(`(() => { const r = document.body.getBoundingClientRect();
        return { x: 0, y: 0, width: Math.ceil(r.width), height: Math.ceil(r.bottom + 8) }; })()`) : rect;
    const { data } = await call("Page.captureScreenshot", { format: "png", clip: { ...clip, scale: 1 } });
    writeFileSync(join(outDir, `${index}.png`), Buffer.from(data, "base64"));
  };
  const mouse = (type, x, y, extra = {}) =>
    call("Input.dispatchMouseEvent", { type, x: rect.x + x, y: rect.y + y, button: "left", ...extra });
  await shot(0);
  const formats = [await evaluate("fxplorerPage.format")];
  for (let i = 0; i < steps.length; ++i) {
    const [kind, ...args] = steps[i].split(":");
    const restarts = await evaluate("fxplorerPage.restarts");
    if (kind === "set") {
      const [name, component, value] = args;
      // The slider's own input event: the same code path as a user's drag of it.
      await evaluate(`(() => { const s = document.querySelector('[data-param="${name}"][data-component="${component}"]');
          if (!s) throw new Error("no slider for ${name}"); s.value = "${value}";
          s.dispatchEvent(new Event("input", { bubbles: true })); })()`);
    } else if (kind === "drag") {
      const [dx, dy] = args.map(Number);
      const x0 = rect.width / 2, y0 = rect.height / 2;
      await mouse("mousePressed", x0, y0, { clickCount: 1, buttons: 1 });
      for (let k = 1; k <= 4; ++k) await mouse("mouseMoved", x0 + (dx * k) / 4, y0 + (dy * k) / 4, { buttons: 1 });
      await mouse("mouseReleased", x0 + dx, y0 + dy, { clickCount: 1 });
    } else if (kind === "load") {
      await call("Page.navigate", { url: "about:blank" });  // a new document, even for the same file
      await load(args.join(":").split("&").filter(Boolean));
    } else if (kind === "page") {
      await shot(i + 1, true);
      formats.push(await evaluate("fxplorerPage.format"));
      continue;
    } else if (kind === "wheel") {
      await mouse("mouseWheel", rect.width / 2, rect.height / 2, { button: "none", deltaX: 0, deltaY: Number(args[0]) });
    } else {
      throw new Error("unknown step " + steps[i]);
    }
    // An input event may be handled after its dispatch returns: wait until it restarted the picture.
    if (kind !== "load")
      await evaluate(`new Promise((ok, no) => { const t0 = Date.now(); (function poll() {
          if (fxplorerPage.restarts > ${restarts}) ok();
          else if (Date.now() - t0 > 10000) no(new Error("step ${steps[i]} changed nothing"));
          else setTimeout(poll, 10); })(); })`);
    await shot(i + 1);
    formats.push(await evaluate("fxplorerPage.format"));
  }
  console.log(JSON.stringify({ formats, shots: steps.length + 1 }));
}

// --pages: the pages of the list, FX_WEB_JOBS tabs at a time (default: half the cores; SwiftShader
// compiles a shader on one core, which is most of a page's time), each tab its own session.
async function drivePages() {
  const list = readFileSync(page, "utf8").split("\n").filter(Boolean);
  const jobs = Math.max(1, Math.min(list.length, Number(process.env.FX_WEB_JOBS) || Math.floor(cpus().length / 2)));
  let next = 0, failed = 0;
  const tab = async () => {
    // A window each: a page in a background tab gets no animation frames, so it would never draw.
    const { targetId } = await send("Target.createTarget", { url: "about:blank", newWindow: true });
    const { sessionId } = await send("Target.attachToTarget", { targetId, flatten: true });
    const call = (method, params) => send(method, params, sessionId);
    await call("Runtime.enable");
    await call("Page.enable");
    const evaluate = async (expression) => {
      const r = await call("Runtime.evaluate", { expression, awaitPromise: true, returnByValue: true });
      if (r.exceptionDetails) throw new Error(r.exceptionDetails.exception?.description || r.exceptionDetails.text);
      return r.result.value;
    };
    while (next < list.length) {
      const path = list[next++];
      const t0 = Date.now();
      const url = pathToFileURL(resolve(path)).href + "#samples=" + samples;
      const thrown = [];
      exceptions.set(sessionId, thrown);
      let result;
      try {
        await call("Page.navigate", { url });
        // The page's own verdict: its samples, or the error its status line shows (a shader the
        // browser refused, a WebGL error), within two minutes (SwiftShader compiles slowly, the
        // more so on a loaded machine).
        result = await evaluate(`new Promise((ok) => { const t0 = Date.now(); (function poll() {
            const p = window.fxplorerPage;
            if (p && location.href === ${JSON.stringify(url)}) {
              p.whenSamples(${samples}).then(
                () => ok({ samples: p.samples, format: p.format, error: p.error }),
                (e) => ok({ samples: p.samples, format: p.format, error: String(e.message || e) }));
            } else if (Date.now() - t0 > 30000) ok({ error: "no fxplorerPage after 30 s" });
            else setTimeout(poll, 20); })();
            setTimeout(() => ok({ error: "not " + ${samples} + " samples after 120 s" }), 120000); })`);
      } catch (e) {
        result = { error: "drive_page: " + e.message };
      }
      if (!result.error && thrown.length) result.error = "exception: " + thrown[0];
      const ok = !result.error && result.samples >= samples;
      if (!ok) ++failed;
      console.log(JSON.stringify({ page: path, ok, error: result.error || null, samples: result.samples ?? 0,
                                   format: result.format || "", ms: Date.now() - t0 }));
    }
  };
  await Promise.all(Array.from({ length: jobs }, tab));
  return failed ? 1 : 0;
}
