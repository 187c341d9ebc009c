// A small time-series chart on a canvas: one curve, optional horizontal
// reference lines, and a cursor at the current time.

export interface HLine { y: number; color: string; label: string }

export class Chart {
  private ctx: CanvasRenderingContext2D;
  private t: number[] = [];
  private y: (number | null)[] = [];
  private lines: HLine[] = [];
  private yMin = 0;
  private yMax = 1;

  constructor(private canvas: HTMLCanvasElement, private title: string, private color: string) {
    const ctx = canvas.getContext("2d");
    if (!ctx) throw new Error("no 2d canvas");
    this.ctx = ctx;
  }

  /// A new title (the curve's quantity and unit).
  setTitle(title: string): void {
    this.title = title;
  }

  setData(t: number[], y: (number | null)[], lines: HLine[] = []): void {
    this.t = t;
    this.y = y;
    this.lines = lines;
    const vals = y.filter((v): v is number => v !== null).concat(lines.map((l) => l.y));
    let lo = Math.min(0, ...vals);
    let hi = Math.max(...vals, lo + 1e-9);
    const pad = 0.05 * (hi - lo);
    this.yMin = lo < 0 ? lo - pad : 0;
    this.yMax = hi + pad;
  }

  draw(cursor: number): void {
    const { canvas, ctx } = this;
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * dpr) || canvas.height !== Math.round(h * dpr)) {
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const L = 46, R = 8, T = 18, B = 18;
    const t0 = this.t[0] ?? 0, t1 = this.t[this.t.length - 1] ?? 1;
    const X = (t: number) => L + ((t - t0) / (t1 - t0 || 1)) * (w - L - R);
    const Y = (v: number) => T + (1 - (v - this.yMin) / (this.yMax - this.yMin)) * (h - T - B);
    ctx.font = "11px sans-serif";
    ctx.fillStyle = "#333";
    ctx.fillText(this.title, L, 12);
    ctx.strokeStyle = "#bbb";
    ctx.lineWidth = 1;
    ctx.strokeRect(L, T, w - L - R, h - T - B);
    ctx.fillStyle = "#666";
    for (const v of [this.yMin, (this.yMin + this.yMax) / 2, this.yMax]) {
      const span = this.yMax - this.yMin;
      ctx.fillText(v.toFixed(span >= 10 ? 0 : span >= 1 ? 1 : Math.min(4, 1 - Math.floor(Math.log10(span)))), 2, Y(v) + 4);
    }
    ctx.fillText(`${t0.toFixed(0)} s`, L, h - 4);
    ctx.fillText(`${t1.toFixed(0)} s`, w - R - 30, h - 4);
    for (const l of this.lines) {
      ctx.strokeStyle = l.color;
      ctx.setLineDash([4, 3]);
      ctx.beginPath();
      ctx.moveTo(L, Y(l.y));
      ctx.lineTo(w - R, Y(l.y));
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = l.color;
      ctx.fillText(l.label, w - R - 70, Y(l.y) - 3);
    }
    ctx.strokeStyle = this.color;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    let pen = false;
    for (let i = 0; i < this.t.length; i++) {
      const v = this.y[i];
      if (v === null) {
        pen = false;
        continue;
      }
      if (pen) ctx.lineTo(X(this.t[i]), Y(v));
      else ctx.moveTo(X(this.t[i]), Y(v));
      pen = true;
    }
    ctx.stroke();
    if (this.t.length) {
      ctx.strokeStyle = "#d00";
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(X(cursor), T);
      ctx.lineTo(X(cursor), h - B);
      ctx.stroke();
    }
  }
}
