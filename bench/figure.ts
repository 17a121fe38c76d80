/**
 * Self-describing line figures a family can add beside its accuracy rows (error against a
 * parameter, one line per method): stored as is in results.json under the family's name, and drawn
 * as an SVG line chart from {@link lineChartSpec} (rendered by bench/chart.ts, as every chart is).
 */
import type * as vl from 'vega-lite';

export interface Axis {
  title: string;
  /** unit of the values, '' for a pure number */
  unit: string;
  scale: 'linear' | 'log';
}

export interface Series {
  name: string;
  /** drawn dashed (a secondary variant of another line) */
  dashed?: boolean;
  points: { x: number; y: number }[];
}

export interface Figure {
  /** file name of the chart without extension, e.g. 'depth-precision' */
  id: string;
  title: string;
  subtitle?: string | string[];
  x: Axis;
  y: Axis;
  series: Series[];
}

function axisTitle(a: Axis): string {
  return a.unit ? `${a.title} (${a.unit})` : a.title;
}

/**
 * A Vega-Lite line chart of the figure: one coloured line per series, text 12 px or larger;
 * `interactive` (the docs site) adds a tooltip of each point's figures.
 */
export function lineChartSpec(fig: Figure, interactive = false): vl.TopLevelSpec {
  const values = fig.series.flatMap((s) =>
    s.points
      .filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y) && (fig.y.scale !== 'log' || p.y > 0))
      .map((p) => ({ series: s.name, dashed: s.dashed === true, x: p.x, y: p.y })),
  );
  return {
    $schema: 'https://vega.github.io/schema/vega-lite/v6.json',
    title: { text: fig.title, subtitle: fig.subtitle ?? '', fontSize: 16, subtitleFontSize: 12, anchor: 'start' },
    width: 680,
    height: 400,
    data: { values },
    mark: { type: 'line', strokeWidth: 2.5, ...(interactive ? { point: { size: 30 }, tooltip: { content: 'data' } } : {}) },
    encoding: {
      x: { field: 'x', type: 'quantitative', scale: { type: fig.x.scale }, title: axisTitle(fig.x), axis: { format: '~e' } },
      y: { field: 'y', type: 'quantitative', scale: { type: fig.y.scale }, title: axisTitle(fig.y), axis: { format: '~e' } },
      color: {
        field: 'series',
        type: 'nominal',
        title: null,
        sort: fig.series.map((s) => s.name),
        legend: { orient: 'bottom', direction: 'vertical', labelLimit: 0, symbolStrokeWidth: 3 },
      },
      strokeDash: {
        field: 'dashed',
        type: 'nominal',
        legend: null,
        scale: {
          domain: [false, true],
          range: [
            [1, 0],
            [6, 4],
          ],
        },
      },
    },
    config: {
      font: 'sans-serif',
      axis: { labelFontSize: 12, titleFontSize: 13 },
      legend: { labelFontSize: 12, titleFontSize: 12 },
    },
  } as vl.TopLevelSpec;
}
