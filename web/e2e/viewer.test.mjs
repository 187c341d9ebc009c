// End-to-end test of the viewer at GET / in Debian's Chromium, driven by
// playwright-core, against a running server: NULLPATH_URL (e.g.
// http://127.0.0.1:PORT). Run by tests/browser.sh. Writes the screenshot to
// $VIEWER_SCREENSHOT (default ../out/viewer.png).

import { test } from "node:test";
import assert from "node:assert/strict";
import { mkdirSync } from "node:fs";
import { dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const BASE = process.env.NULLPATH_URL;
if (!BASE) throw new Error("set NULLPATH_URL to the server's base address");
const here = dirname(fileURLToPath(import.meta.url));
const SHOT = resolve(process.env.VIEWER_SCREENSHOT ?? resolve(here, "../../out/viewer.png"));
const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";

const minClearance = (page) => page.locator("#report-min-clearance").innerText();
const tNow = (page) => page.evaluate(() => Number(document.body.dataset.t ?? "NaN"));

/// Click re-plan and wait for the plan to finish (state ready or error).
async function replan(page) {
  await page.evaluate(() => (document.body.dataset.state = "stale"));
  await page.click("#plan");
  await page.waitForFunction(() => ["ready", "error"].includes(document.body.dataset.state ?? ""), null, {
    timeout: 60_000,
  });
  return page.evaluate(() => document.body.dataset.state);
}

test("viewer", { timeout: 240_000 }, async (t) => {
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-quic",
      "--no-first-run", "--disable-component-update", "--disable-sync",
      // WebGL on the CPU (no GPU here).
      "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    ],
  });
  const page = await browser.newPage({ viewport: { width: 1400, height: 820 } });
  const consoleErrors = [];
  page.on("console", (m) => m.type() === "error" && consoleErrors.push(m.text()));
  page.on("pageerror", (e) => consoleErrors.push(`pageerror: ${e.message}`));
  try {
    await t.test("the page loads the study and plans it with no console errors", async () => {
      const resp = await page.goto(`${BASE}/`);
      assert.equal(resp.status(), 200);
      await page.waitForFunction(() => document.body.dataset.state === "ready", null, { timeout: 60_000 });
      assert.equal(await page.locator("#scenario").inputValue(), "study");
      assert.match(await minClearance(page), /^\d+\.\d+ mm$/);
      assert.equal(await page.locator("#report-collision").innerText(), "no");
      const box = await page.locator("#view canvas").boundingBox();
      assert.ok(box && box.width > 300 && box.height > 300, `3D canvas ${JSON.stringify(box)}`);
      assert.deepEqual(consoleErrors, []);
    });

    await t.test("the study plays, pauses and scrubs", async () => {
      const t0 = await tNow(page);
      await page.waitForTimeout(1000);
      const t1 = await tNow(page);
      assert.ok(t1 > t0 + 0.5, `time cursor advances: ${t0} -> ${t1}`);
      await page.click("#play"); // pause
      const p0 = await tNow(page);
      await page.waitForTimeout(400);
      assert.equal(await tNow(page), p0, "paused: the cursor stays");
      await page.locator("#scrub").fill("1500"); // sample 1500 of 2001 (0.04 s apart)
      await page.waitForTimeout(200);
      const ts = await tNow(page);
      assert.ok(Math.abs(ts - 60) < 0.05, `scrubbed to 60 s, got ${ts}`);
      assert.match(await page.locator("#time").innerText(), /t = 60\.00 s/);
      await page.click("#play"); // play again
      await page.waitForTimeout(300);
      assert.ok((await tNow(page)) !== ts, "playing again");
    });

    await t.test("an obstacle edit re-plans and changes the min clearance", async () => {
      const before = await minClearance(page);
      await page.locator('[data-field="obstacles[1].radius"]').fill("0.07");
      assert.equal(await replan(page), "ready");
      const after = await minClearance(page);
      assert.notEqual(after, before);
      assert.ok(parseFloat(after) < parseFloat(before), `a wider cylinder is closer: ${before} -> ${after}`);
      assert.deepEqual(consoleErrors, []);
    });

    await t.test("a negative radius shows the API's error next to the field", async () => {
      const input = page.locator('[data-field="obstacles[0].radius"]');
      await input.fill("-0.05");
      assert.equal(await replan(page), "error");
      const msg = page.locator('.field-error[data-for="obstacles[0].radius"]');
      await msg.waitFor({ state: "visible" });
      assert.match(await msg.innerText(), /must be in \[1e-9, 1e6\] \[m\]/);
      assert.equal(await input.getAttribute("aria-invalid"), "true");
      // Right after the input's label.
      const adjacent = await input.evaluate(
        (el) => el.closest("label").nextElementSibling?.dataset.for ?? null,
      );
      assert.equal(adjacent, "obstacles[0].radius");
      assert.match(await page.locator("#status").innerText(), /^422 /);
      // The only console error: Chromium's note of the 422 response.
      assert.ok(consoleErrors.every((e) => /status of 422/.test(e)), consoleErrors.join("\n"));
      // Fixed, the error goes.
      await input.fill("0.05");
      await page.locator('[data-field="obstacles[1].radius"]').fill("0.05"); // the study again
      assert.equal(await replan(page), "ready");
      assert.equal(await page.locator(".field-error").count(), 0);
    });

    await t.test("a stored plan opens from its URL (/?plan=ID)", async () => {
      const spec = await (await fetch(`${BASE}/v1/scenarios/study`)).json();
      spec.name = "stored_study";
      spec.timing.duration = 4;
      const stored = await fetch(`${BASE}/v1/plans`, {
        method: "POST",
        headers: { "Content-Type": "application/json" },
        body: JSON.stringify(spec),
      });
      assert.equal(stored.status, 201);
      const rec = await stored.json();
      const resp = await page.goto(`${BASE}${rec.links.viewer}`);
      assert.equal(resp.status(), 200);
      await page.waitForFunction(() => ["ready", "error"].includes(document.body.dataset.state ?? ""), null, {
        timeout: 60_000,
      });
      assert.equal(await page.evaluate(() => document.body.dataset.state), "ready");
      assert.match(await page.locator("#status").innerText(), new RegExp(`stored plan stored_study \\(${rec.id}\\): 401 samples`));
      assert.equal(await page.locator("#scrub").getAttribute("max"), "400");
      assert.equal(await minClearance(page), `${(rec.report.clearance.min_m * 1e3).toFixed(2)} mm`);
      // Back to the study for the screenshot.
      await page.goto(`${BASE}/`);
      await page.waitForFunction(() => document.body.dataset.state === "ready", null, { timeout: 60_000 });
    });

    await t.test("a planned motion (the goal task panda_post_goal) plays", async () => {
      await page.evaluate(() => (document.body.dataset.state = "stale"));
      await page.locator("#scenario").selectOption("panda_post_goal");
      await page.waitForFunction(() => ["ready", "error"].includes(document.body.dataset.state ?? ""), null, {
        timeout: 60_000,
      });
      assert.equal(await page.evaluate(() => document.body.dataset.state), "ready", await page.locator("#status").innerText());
      assert.equal(await page.locator("#report-solved").innerText(), "yes");
      assert.equal(await page.locator("#report-certified").innerText(), "yes");
      assert.equal(await page.locator("#report-collision").innerText(), "no");
      // The report's minimum clearance is the server's.
      const spec = await (await fetch(`${BASE}/v1/scenarios/panda_post_goal`)).json();
      const run = await (await fetch(`${BASE}/v1/plan`, {
        method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(spec),
      })).json();
      assert.equal(await minClearance(page), `${(run.report.clearance.min_m * 1e3).toFixed(2)} mm`);
      assert.equal(await page.locator("#scrub").getAttribute("max"), String(run.samples.length - 1));
      // The goal task has no controller or time law: those fields are off.
      assert.equal(await page.locator("#k0").isDisabled(), true);
      assert.equal(await page.locator("#half-period").isDisabled(), true);
      // It plays (paused by the earlier test? make sure it runs).
      if ((await page.locator("#play").innerText()) === "Play") await page.click("#play");
      const t0 = await tNow(page);
      await page.waitForTimeout(700);
      const t1 = await tNow(page);
      assert.ok(t1 !== t0, `time cursor moves: ${t0} -> ${t1}`);
      assert.match(await page.locator("#now-joint-speed").innerText(), /rad\/s$/);
      // Scrubbing to the last sample shows the goal.
      await page.click("#play"); // pause
      await page.locator("#scrub").fill(String(run.samples.length - 1));
      await page.waitForTimeout(200);
      assert.ok(Math.abs((await tNow(page)) - run.report.duration_s) < 1e-3);
      await page.click("#play");
      assert.ok(consoleErrors.every((e) => /status of 422/.test(e)), consoleErrors.join("\n"));
      // Back to the study for the screenshot.
      await page.goto(`${BASE}/`);
      await page.waitForFunction(() => document.body.dataset.state === "ready", null, { timeout: 60_000 });
    });

    await t.test("a pose run shows the tool frame as axes at the tool pose", async () => {
      // The study's position task has no rotation: no tool axes.
      assert.equal(await page.evaluate(() => document.body.dataset.toolAxes), "hidden");
      await page.evaluate(() => (document.body.dataset.state = "stale"));
      await page.selectOption("#scenario", "pose_study");
      await page.waitForFunction(() => ["ready", "error"].includes(document.body.dataset.state ?? ""), null, {
        timeout: 60_000,
      });
      assert.equal(await page.evaluate(() => document.body.dataset.state), "ready");
      await page.waitForFunction(() => document.body.dataset.toolAxes === "shown", null, { timeout: 10_000 });
      // pose_study keeps the tool pointing straight down: its z axis is -z.
      const z = (await page.evaluate(() => document.body.dataset.toolZ)).split(",").map(Number);
      assert.equal(z.length, 3);
      assert.ok(Math.hypot(z[0], z[1], z[2] + 1) < 1e-3, `tool z axis ${z}`);
      assert.deepEqual(consoleErrors.filter((e) => !/status of 422/.test(e)), []);
      await page.evaluate(() => (document.body.dataset.state = "stale"));
      await page.selectOption("#scenario", "study");
      await page.waitForFunction(() => document.body.dataset.state === "ready", null, { timeout: 60_000 });
      await page.waitForFunction(() => document.body.dataset.toolAxes === "hidden", null, { timeout: 10_000 });
    });

    await t.test("screenshot", async () => {
      await page.click("#play"); // pause
      await page.locator("#scrub").fill("250"); // 10 s: the arm between the cylinders
      await page.waitForTimeout(300);
      mkdirSync(dirname(SHOT), { recursive: true });
      await page.screenshot({ path: SHOT });
      console.log(`# screenshot: ${SHOT}`);
    });
  } finally {
    await browser.close();
  }
});
