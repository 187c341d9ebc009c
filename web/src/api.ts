// Types of the service's JSON (the parts the viewer reads) and the fetch helpers.

export type V3 = [number, number, number];

export interface Motion { type: string; [k: string]: unknown }
export interface Obstacle {
  shape: "cylinder" | "sphere" | "capsule" | "box" | "mesh" | "convex_hull" | "point_cloud";
  name?: string;
  center?: V3;
  radius?: number;
  height?: number;
  axis?: V3;
  from?: V3;
  to?: V3;
  half_extents?: V3;
  rpy?: V3;
  /** Quaternion [x, y, z, w] (MoveIt order). */
  orientation?: [number, number, number, number];
  vertices?: V3[];
  triangles?: V3[];
  points?: V3[];
  scale?: number;
  file?: string;
  motion?: Motion;
}

export interface Spec {
  name?: string;
  description?: string;
  robot: unknown;
  path: { type: string; from?: V3; to?: V3; points?: V3[] };
  timing: { half_period: number; t_start?: number; duration: number };
  control: { dt?: number; k?: number | V3; k0?: number; mode?: string; [k: string]: unknown };
  obstacles: Obstacle[];
  link_radius?: number;
  safety_margin?: number;
  output?: { sample_dt: number };
  [k: string]: unknown;
}

export interface PairName { link: string; obstacle: string }
export interface ClosestPoints { point_on_link: V3; point_on_obstacle: V3; normal: V3 }

export interface Sample {
  t: number;
  q?: number[];
  q_dot?: number[];
  p: V3;
  /** Absent in a planned motion (no path to follow). */
  p_desired?: V3;
  error_m?: number;
  clearance: number | null;
  closest: PairName | null;
  segments: number[][];
  closest_points: ClosestPoints | null;
  obstacle_offsets?: V3[];
  /** Tool orientation, unit quaternion [x, y, z, w] (world); tasks with orientation rows only. */
  rotation?: [number, number, number, number];
}

export interface Report {
  scenario: string;
  links: string[];
  mode: string;
  start: { method: string; converged: boolean };
  tracking: { max_error_m: number; max_error_t_s: number; mean_error_m: number; rms_error_m: number };
  clearance: {
    min_m: number | null;
    min_t_s: number | null;
    min_pair: PairName | null;
    safety_margin_m: number;
    collision: boolean;
    time_below_margin_s: number;
  };
  timing: { steps: number; sample_dt_s: number; duration_s: number; compute_s: number };
}

/** The report of a planned run (a goal task: `goal` instead of `path`). */
export interface PlannedReport {
  kind: "plan";
  name: string;
  solved: boolean;
  failure?: string;
  certified: boolean;
  clearance: { min_m: number; link: string; obstacle: string; self_collision: boolean } | null;
  timing: { planning_us: number; simplification_us: number; total_us: number };
  duration_s: number;
  length_rad: number;
  waypoints: number[][];
  evaluations: number;
  nodes: number;
  links: string[];
  link_radii_m: number[];
}

export interface Plan { samples: Sample[]; report: Report | PlannedReport }

export const isPlanned = (r: Report | PlannedReport): r is PlannedReport => (r as PlannedReport).kind === "plan";
export interface Robot { capsules: { link: string; radius_m: number }[] }
export interface ApiErrorBody { error: { code: string; message: string; field: string | null } }

export class ApiError extends Error {
  constructor(readonly status: number, readonly code: string, message: string, readonly field: string | null) {
    super(message);
  }
}

/// `#token=...` in the page address: sent as a bearer token (services started with --token).
function headers(json: boolean): Record<string, string> {
  const h: Record<string, string> = {};
  const m = /(?:^#|&)token=([^&]+)/.exec(location.hash);
  if (m) h["Authorization"] = `Bearer ${decodeURIComponent(m[1])}`;
  if (json) h["Content-Type"] = "application/json";
  return h;
}

async function call<T>(method: string, path: string, body?: unknown): Promise<T> {
  const resp = await fetch(path, {
    method,
    headers: headers(body !== undefined),
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await resp.text();
  let doc: unknown = null;
  try {
    doc = JSON.parse(text);
  } catch {
    /* not JSON: reported below */
  }
  if (!resp.ok) {
    const e = (doc as ApiErrorBody | null)?.error;
    throw new ApiError(resp.status, e?.code ?? "http", e?.message ?? `HTTP ${resp.status}`, e?.field ?? null);
  }
  if (doc === null) throw new ApiError(resp.status, "bad_response", "the response is not JSON", null);
  return doc as T;
}

export const api = {
  scenarios: () => call<{ scenarios: { name: string; description: string | null }[] }>("GET", "/v1/scenarios"),
  scenario: (name: string) => call<Spec>("GET", `/v1/scenarios/${encodeURIComponent(name)}`),
  robot: (name: string) => call<Robot>("GET", `/v1/robots/${encodeURIComponent(name)}`),
  plan: (spec: Spec) => call<Plan>("POST", "/v1/plan?include=geometry", spec),
  storedPlan: (id: string) => call<{ id: string; name: string; spec: Spec }>("GET", `/v1/plans/${encodeURIComponent(id)}`),
  storedSamples: (id: string) => call<Plan>("GET", `/v1/plans/${encodeURIComponent(id)}/samples?include=geometry`),
};
