// The viewer page: load a scenario or a spec, edit it, plan, and play the result.

import { api, ApiError, isPlanned, Plan, PlannedReport, Report, Spec, V3 } from "./api";
import { Chart } from "./chart";
import { View, webglAvailable } from "./scene";

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;
const MAX_SAMPLES = 2000;

let spec: Spec | null = null;
let plan: Plan | null = null;
let robotRadius = 0.063;
let playing = true;
let tNow = 0;

// Without WebGL the 3D view says so in its place; the plots and the report still work.
const view: Pick<View, "render" | "setPlan" | "show"> = webglAvailable()
  ? new View($("view"))
  : (() => {
      const note = document.createElement("p");
      note.id = "no-webgl";
      note.textContent = "This browser has no WebGL: the 3D view is not available (the plots and the report below still work).";
      $("view").appendChild(note);
      return { render() {}, setPlan() {}, show() {} };
    })();
const errChart = new Chart($<HTMLCanvasElement>("chart-error"), "|e| [mm]", "#1f4fd1");
const clrChart = new Chart($<HTMLCanvasElement>("chart-clearance"), "clearance [mm]", "#2b8a3e");

function setStatus(text: string, error = false): void {
  const s = $("status");
  s.textContent = text;
  s.classList.toggle("error", error);
}

// --- field errors ---------------------------------------------------------------------

function clearFieldErrors(): void {
  document.querySelectorAll(".field-error").forEach((e) => e.remove());
  document.querySelectorAll("[aria-invalid]").forEach((e) => e.removeAttribute("aria-invalid"));
}

/// Show `message` next to the input whose data-field is the longest prefix of
/// `field` (obstacles[0].center[1] -> the input of obstacles[0].center[1] or
/// obstacles[0].center); false when no input matches.
function showFieldError(field: string, message: string): boolean {
  let best: HTMLElement | null = null;
  let bestLen = -1;
  document.querySelectorAll<HTMLElement>("[data-field]").forEach((el) => {
    const f = el.dataset.field!;
    const prefix = field === f || field.startsWith(f + ".") || field.startsWith(f + "[");
    if (prefix && f.length > bestLen) {
      best = el;
      bestLen = f.length;
    }
  });
  if (!best) return false;
  const el: HTMLElement = best;
  el.setAttribute("aria-invalid", "true");
  const msg = document.createElement("span");
  msg.className = "field-error";
  msg.dataset.for = el.dataset.field;
  msg.textContent = message;
  (el.closest("label") ?? el).insertAdjacentElement("afterend", msg);
  return true;
}

// --- the form --------------------------------------------------------------------------

function num(id: string, v: number | undefined): void {
  $<HTMLInputElement>(id).value = v === undefined ? "" : String(v);
}

function renderForm(s: Spec): void {
  const c = s.control ?? {};
  // A goal task has no controller: its fields are off.
  for (const id of ["mode", "k", "k0"]) $<HTMLInputElement>(id).disabled = isGoalTask(s);
  $<HTMLSelectElement>("mode").value = c.mode ?? "nullspace_gradient";
  $<HTMLInputElement>("k").value = c.k === undefined ? "" : Array.isArray(c.k) ? c.k.join(", ") : String(c.k);
  num("k0", c.k0);
  // A goal task has no time law: its field is off.
  num("half-period", s.timing?.half_period);
  $<HTMLInputElement>("half-period").disabled = s.timing === undefined;
  const box = $("obstacles");
  box.innerHTML = "";
  s.obstacles.forEach((o, i) => {
    const fs = document.createElement("fieldset");
    const legend = document.createElement("legend");
    legend.textContent = `${o.name ?? `obstacle${i}`} (${o.shape})`;
    fs.appendChild(legend);
    const input = (label: string, field: string, value: number) => {
      const l = document.createElement("label");
      l.innerHTML = `<span class="k"></span>`;
      l.querySelector("span")!.textContent = label;
      const inp = document.createElement("input");
      inp.type = "number";
      inp.step = "any";
      inp.value = String(value);
      inp.dataset.field = `obstacles[${i}].${field}`;
      l.appendChild(inp);
      fs.appendChild(l);
    };
    if (o.center) {
      const l = document.createElement("label");
      l.innerHTML = `<span class="k">center [m]</span>`;
      const wrap = document.createElement("span");
      wrap.dataset.field = `obstacles[${i}].center`;
      o.center.forEach((v, j) => {
        const inp = document.createElement("input");
        inp.type = "number";
        inp.step = "any";
        inp.value = String(v);
        inp.dataset.field = `obstacles[${i}].center[${j}]`;
        inp.setAttribute("aria-label", `center ${"xyz"[j]}`);
        wrap.appendChild(inp);
      });
      l.appendChild(wrap);
      fs.appendChild(l);
    }
    if (o.radius !== undefined) input("radius [m]", "radius", o.radius);
    if (o.height !== undefined) input("height [m]", "height", o.height);
    box.appendChild(fs);
  });
}

class FormError extends Error {
  constructor(readonly field: string, message: string) {
    super(message);
  }
}

function readNumber(el: HTMLInputElement): number {
  const v = el.value.trim();
  const x = Number(v);
  if (v === "" || !Number.isFinite(x)) throw new FormError(el.dataset.field!, "not a number");
  return x;
}

/// The spec with the form's values (a goal task takes only the obstacles:
/// it has no path to follow, so no controller and no time law).
function readForm(base: Spec): Spec {
  const s: Spec = JSON.parse(JSON.stringify(base));
  if (isGoalTask(s)) {
    readObstacles(s);
    return s;
  }
  s.control.mode = $<HTMLSelectElement>("mode").value;
  const kText = $<HTMLInputElement>("k").value.trim();
  const ks = kText.split(/[\s,]+/).filter((x) => x !== "").map(Number);
  if (!(ks.length === 1 || ks.length === 3) || ks.some((x) => !Number.isFinite(x))) {
    throw new FormError("control.k", "one number, or three (kx, ky, kz)");
  }
  s.control.k = ks.length === 1 ? ks[0] : (ks as V3);
  s.control.k0 = readNumber($("k0"));
  if (s.timing) s.timing.half_period = readNumber($("half-period"));
  readObstacles(s);
  return s;
}

const isGoalTask = (s: Spec) => (s as { goal?: unknown }).goal !== undefined;

/// The obstacle inputs into `s.obstacles`.
function readObstacles(s: Spec): void {
  document.querySelectorAll<HTMLInputElement>("#obstacles input[data-field]").forEach((el) => {
    const m = /^obstacles\[(\d+)\]\.(\w+)(?:\[(\d)\])?$/.exec(el.dataset.field!);
    if (!m) return;
    const o = s.obstacles[Number(m[1])] as unknown as Record<string, number | number[]>;
    if (m[3] !== undefined) (o[m[2]] as number[])[Number(m[3])] = readNumber(el);
    else o[m[2]] = readNumber(el);
  });
}

// --- planning --------------------------------------------------------------------------

async function replan(): Promise<void> {
  if (!spec) return;
  clearFieldErrors();
  let edited: Spec;
  try {
    edited = readForm(spec);
  } catch (e) {
    if (e instanceof FormError) {
      showFieldError(e.field, e.message);
      setStatus(`${e.field}: ${e.message}`, true);
      return;
    }
    throw e;
  }
  // Fewer samples than the spec asks for keeps the response small; the
  // report's figures cover every control step all the same.
  const req: Spec = JSON.parse(JSON.stringify(edited));
  if (!isGoalTask(edited)) {
    const want = edited.output?.sample_dt ?? 0.01;
    req.output = { sample_dt: Math.max(want, edited.timing.duration / MAX_SAMPLES) };
  }
  document.body.dataset.state = "planning";
  setStatus("planning…");
  const started = performance.now();
  try {
    const p = await api.plan(req);
    spec = edited;
    setPlan(p, edited);
    setStatus(`planned in ${((performance.now() - started) / 1000).toFixed(2)} s (${p.samples.length} samples)`);
    document.body.dataset.state = "ready";
  } catch (e) {
    document.body.dataset.state = "error";
    if (e instanceof ApiError) {
      const placed = e.field !== null && showFieldError(e.field, e.message);
      setStatus(`${e.status} ${e.code}${e.field ? ` (${e.field})` : ""}: ${placed ? "see the field" : e.message}`, true);
    } else {
      setStatus(String(e), true);
    }
  }
}

function setPlan(p: Plan, s: Spec): void {
  plan = p;
  const r = p.report;
  if (isPlanned(r)) {
    // A planned motion: no task error; the joint speed instead, and no margin line.
    if (p.samples.length === 0) {
      renderPlannedReport(r);
      return;
    }
    const t = p.samples.map((x) => x.t);
    view.setPlan(p.samples, r.links, r.link_radii_m, s.obstacles ?? []);
    errChart.setTitle("|q_dot| [rad/s]");
    errChart.setData(t, p.samples.map((x) => Math.hypot(...(x.q_dot ?? []))));
    clrChart.setData(t, p.samples.map((x) => (x.clearance === null ? null : x.clearance * 1e3)), [
      { y: 0, color: "#b00020", label: "contact" },
    ]);
    const scrub = $<HTMLInputElement>("scrub");
    scrub.max = String(p.samples.length - 1);
    tNow = Math.min(tNow, t[t.length - 1]);
    renderPlannedReport(r);
    return;
  }
  const t = p.samples.map((x) => x.t);
  view.setPlan(p.samples, r.links, s.link_radius ?? robotRadius, s.obstacles);
  errChart.setTitle("|e| [mm]");
  errChart.setData(t, p.samples.map((x) => (x.error_m ?? 0) * 1e3));
  const margin = r.clearance.safety_margin_m * 1e3;
  clrChart.setData(t, p.samples.map((x) => (x.clearance === null ? null : x.clearance * 1e3)), [
    { y: margin, color: "#e67700", label: "safety margin" },
    { y: 0, color: "#b00020", label: "contact" },
  ]);
  const scrub = $<HTMLInputElement>("scrub");
  scrub.max = String(p.samples.length - 1);
  tNow = Math.min(tNow, t[t.length - 1]);
  renderReport(r);
}

const mm = (m: number | null | undefined) => (m === null || m === undefined ? "–" : `${(m * 1e3).toFixed(2)} mm`);

function dl(id: string, rows: [string, string, string?][]): void {
  const el = $(id);
  el.innerHTML = "";
  for (const [k, v, cls] of rows) {
    const dt = document.createElement("dt");
    dt.textContent = k;
    const dd = document.createElement("dd");
    dd.textContent = v;
    dd.id = `${id}-${k.replace(/\W+/g, "-").toLowerCase()}`;
    if (cls) dd.className = cls;
    el.append(dt, dd);
  }
}

function renderReport(r: Report): void {
  const c = r.clearance;
  dl("report", [
    ["scenario", r.scenario],
    ["mode", r.mode],
    ["max error", `${mm(r.tracking.max_error_m)} at ${r.tracking.max_error_t_s.toFixed(2)} s`],
    ["mean error", mm(r.tracking.mean_error_m)],
    ["rms error", mm(r.tracking.rms_error_m)],
    ["min clearance", mm(c.min_m)],
    ["at", c.min_t_s === null ? "–" : `${c.min_t_s.toFixed(3)} s`],
    ["pair", c.min_pair ? `${c.min_pair.link} / ${c.min_pair.obstacle}` : "–"],
    ["below margin", `${c.time_below_margin_s.toFixed(2)} s`],
    ["collision", c.collision ? "yes" : "no", c.collision ? "bad" : "good"],
    ["steps", `${r.timing.steps} (${r.timing.compute_s.toFixed(2)} s)`],
  ]);
}

/// The report of a planned motion (ids match the path run's where the
/// quantity is the same: min clearance, pair, collision).
function renderPlannedReport(r: PlannedReport): void {
  const c = r.clearance;
  const us = (x: number) => (x < 1e4 ? `${x.toFixed(0)} us` : `${(x / 1e3).toFixed(1)} ms`);
  dl("report", [
    ["scenario", r.name],
    ["mode", "planned (RRT-Connect, certified)"],
    ["solved", r.solved ? "yes" : `no: ${r.failure ?? "no solution"}`, r.solved ? "good" : "bad"],
    ["certified", r.certified ? "yes" : "no", r.certified ? "good" : "bad"],
    ["duration", `${r.duration_s.toFixed(2)} s`],
    ["path length", `${r.length_rad.toFixed(3)} rad (${r.waypoints.length} waypoints)`],
    ["min clearance", mm(c?.min_m)],
    ["pair", c ? `${c.link} / ${c.obstacle}${c.self_collision ? " (self)" : ""}` : "–"],
    ["collision", c && c.min_m <= 0 ? "yes" : "no", c && c.min_m <= 0 ? "bad" : "good"],
    ["planning", `${us(r.timing.total_us)} (${r.evaluations} clearance evaluations, ${r.nodes} nodes)`],
  ]);
}

// --- playback ----------------------------------------------------------------------------

/// The last sample at or before `t` (samples are in time order).
function sampleAt(t: number): number {
  if (!plan || plan.samples.length === 0) return 0;
  const s = plan.samples;
  let lo = 0, hi = s.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (s[mid].t <= t + 1e-9) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

let last = performance.now();
function frame(now: number): void {
  const dtReal = Math.min(0.1, (now - last) / 1000);
  last = now;
  if (plan && plan.samples.length > 0) {
    const end = plan.samples[plan.samples.length - 1].t;
    if (playing) {
      tNow += dtReal * Number($<HTMLSelectElement>("speed").value);
      if (tNow > end) tNow = 0;
    }
    const i = sampleAt(tNow);
    const s = plan.samples[i];
    view.show(s);
    $<HTMLInputElement>("scrub").value = String(i);
    $("time").textContent = `t = ${tNow.toFixed(2)} s`;
    document.body.dataset.t = tNow.toFixed(3);
    errChart.draw(tNow);
    clrChart.draw(tNow);
    dl("now", [
      s.error_m === undefined ? ["joint speed", `${Math.hypot(...(s.q_dot ?? [])).toFixed(3)} rad/s`] : ["|e|", mm(s.error_m)],
      ["clearance", mm(s.clearance)],
      ["closest", s.closest ? `${s.closest.link} / ${s.closest.obstacle}` : "–"],
    ]);
  }
  view.render();
  requestAnimationFrame(frame);
}

// --- wiring ------------------------------------------------------------------------------

async function loadScenario(name: string): Promise<void> {
  clearFieldErrors();
  setStatus(`loading ${name}…`);
  try {
    spec = await api.scenario(name);
    ($<HTMLTextAreaElement>("spec-text")).value = JSON.stringify(spec, null, 2);
    renderForm(spec);
    tNow = 0;
    await replan();
  } catch (e) {
    setStatus(e instanceof Error ? e.message : String(e), true);
  }
}

/** Open a stored plan (`/?plan=ID`): its spec in the form, its samples as stored. */
async function loadStored(id: string): Promise<void> {
  clearFieldErrors();
  setStatus(`loading stored plan ${id}…`);
  document.body.dataset.state = "planning";
  try {
    const rec = await api.storedPlan(id);
    const p = await api.storedSamples(id);
    const s = rec.spec;
    // A scene's obstacles come first, then the task's own (as the server builds the world).
    const scene = (s as { scene?: { obstacles?: Spec["obstacles"] } }).scene;
    s.obstacles = [...(scene?.obstacles ?? []), ...(s.obstacles ?? [])];
    delete (s as { scene?: unknown }).scene;
    spec = s;
    ($<HTMLTextAreaElement>("spec-text")).value = JSON.stringify(s, null, 2);
    renderForm(s);
    tNow = 0;
    setPlan(p, s);
    setStatus(`stored plan ${rec.name} (${id}): ${p.samples.length} samples`);
    document.body.dataset.state = "ready";
  } catch (e) {
    document.body.dataset.state = "error";
    setStatus(e instanceof ApiError ? `${e.status} ${e.code}: ${e.message}` : String(e), true);
  }
}

async function useText(): Promise<void> {
  clearFieldErrors();
  try {
    spec = JSON.parse($<HTMLTextAreaElement>("spec-text").value) as Spec;
  } catch (e) {
    showFieldError("spec", `not JSON: ${(e as Error).message}`);
    return;
  }
  if (!Array.isArray(spec.obstacles)) spec.obstacles = [];
  if (!isGoalTask(spec)) spec.control ??= {};
  renderForm(spec);
  tNow = 0;
  await replan();
}

async function init(): Promise<void> {
  $("play").addEventListener("click", () => {
    playing = !playing;
    $("play").textContent = playing ? "Pause" : "Play";
  });
  $("scrub").addEventListener("input", () => {
    if (!plan) return;
    tNow = plan.samples[Number($<HTMLInputElement>("scrub").value)].t;
  });
  $("plan").addEventListener("click", () => void replan());
  $("obstacles").addEventListener("keydown", (e) => {
    if ((e as KeyboardEvent).key === "Enter") void replan();
  });
  $("scenario").addEventListener("change", () => void loadScenario($<HTMLSelectElement>("scenario").value));
  $("spec-load").addEventListener("click", () => void useText());
  $<HTMLInputElement>("spec-file").addEventListener("change", async () => {
    const f = $<HTMLInputElement>("spec-file").files?.[0];
    if (!f) return;
    $<HTMLTextAreaElement>("spec-text").value = await f.text();
    await useText();
  });
  requestAnimationFrame(frame);
  try {
    robotRadius = (await api.robot("xarm7")).capsules[0]?.radius_m ?? robotRadius;
    const list = await api.scenarios();
    const sel = $<HTMLSelectElement>("scenario");
    for (const s of list.scenarios) {
      const o = document.createElement("option");
      o.value = s.name;
      o.textContent = s.name;
      o.title = s.description ?? "";
      sel.appendChild(o);
    }
    const stored = new URLSearchParams(location.search).get("plan");
    const first = list.scenarios.some((s) => s.name === "study") ? "study" : list.scenarios[0]?.name;
    if (stored) {
      await loadStored(stored);
    } else if (first) {
      sel.value = first;
      await loadScenario(first);
    }
  } catch (e) {
    setStatus(e instanceof Error ? e.message : String(e), true);
  }
}

void init();
