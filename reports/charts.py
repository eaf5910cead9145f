"""Plotly figures of the report: the day's signal programs and the forecast against history.

Figures are built here and turned into HTML by `ChartSet.html` in document order, so plotly.js is
inlined once, with the first chart on the page, and every later chart reuses it.
"""

from __future__ import annotations

import datetime as dt

import pandas as pd
import plotly.graph_objects as go
from markupsafe import Markup

from pipeline.plan import IntersectionPlan, minutes

PHASE_COLOURS = {"ETWT": "#1f5fa8", "ELWL": "#7fa9dc", "NTST": "#c8611b", "NLSL": "#f0a868", "PED": "#8a8f98"}
OTHER_COLOUR = "#b9bec7"
FONT = "system-ui, -apple-system, 'Segoe UI', Roboto, 'Helvetica Neue', Arial, sans-serif"
CONFIG = {"displaylogo": False, "responsive": True,
          "modeBarButtonsToRemove": ["select2d", "lasso2d", "autoScale2d"]}


def _layout(fig: go.Figure, height: int, **kw) -> go.Figure:
    # The "none" template keeps plotly's default theme (about 8 kB per figure) out of the page.
    fig.update_layout(template="none", height=height, margin=dict(l=70, r=20, t=36, b=40),
                      font=dict(family=FONT, size=12),
                      paper_bgcolor="white", plot_bgcolor="white", hoverlabel=dict(font_family=FONT), **kw)
    fig.update_xaxes(showline=True, linecolor="#c9ced6", gridcolor="#eef0f3")
    fig.update_yaxes(showline=True, linecolor="#c9ced6", gridcolor="#eef0f3")
    return fig


def timeline_figure(plans: dict[str, IntersectionPlan]) -> go.Figure:
    """One row per plan (incumbent, candidate...): each period a bar split into its phases' greens."""
    fig = go.Figure()
    shown: set[str] = set()
    rows = list(plans)
    for label, ip in plans.items():
        for period in ip.periods:
            start_h, end_h = minutes(period.start) / 60, minutes(period.end) / 60
            span = end_h - start_h
            at = start_h
            for ph in period.phases:
                # Width is the phase's share of the cycle (green + yellow + all-red), so a period's
                # bar shows how the cycle is split, and the split changes where the program does.
                width = span * ph.duration_s / period.cycle_s
                fig.add_trace(go.Bar(
                    y=[label], x=[width], base=[at], orientation="h", name=ph.name,
                    legendgroup=ph.name, showlegend=ph.name not in shown,
                    marker=dict(color=PHASE_COLOURS.get(ph.name, OTHER_COLOUR), line=dict(width=0.5, color="white")),
                    hovertemplate=(f"{label} {period.start}–{period.end}<br>cycle {period.cycle_s} s, "
                                   f"offset {period.offset_s} s<br>{ph.name}: green {ph.green_s} s"
                                   f"{f' (actuated {ph.min_green_s}–{ph.max_green_s} s)' if ph.actuated else ''}, "
                                   f"yellow {ph.yellow_s} s, all-red {ph.all_red_s} s<extra></extra>")))
                shown.add(ph.name)
                at += width
            fig.add_annotation(x=(start_h + end_h) / 2, y=label, text=f"{period.cycle_s} s", showarrow=False,
                               font=dict(color="white", size=11), yshift=0)
    _layout(fig, 96 + 44 * len(rows), barmode="overlay", bargap=0.3,
            legend=dict(orientation="h", yanchor="bottom", y=1.02, x=0, traceorder="normal"))
    fig.update_layout(margin=dict(t=34, b=30))
    fig.update_xaxes(range=[0, 24], tickvals=list(range(0, 25, 2)),
                     ticktext=[f"{h:02d}:00" for h in range(0, 25, 2)], title=None)
    fig.update_yaxes(autorange="reversed", categoryorder="array", categoryarray=rows)
    return fig


def forecast_figure(title: str, forecast: pd.DataFrame, history: dict[str, pd.DataFrame],
                    legend: bool = True) -> go.Figure:
    """P10–P90 band and P50 of the target day over the same weekday of the last weeks.

    `forecast` has columns clock (datetime on a common day), p10, p50, p90; each history frame has
    clock and count, keyed by the date it is from.
    """
    fig = go.Figure()
    greys = ["#d5d9df", "#c2c7cf", "#aab0ba", "#8d94a0"]
    for i, (day, frame) in enumerate(sorted(history.items())):
        fig.add_trace(go.Scatter(x=frame["clock"], y=frame["count"], mode="lines", name=f"{day} (counted)",
                                 line=dict(color=greys[i % len(greys)], width=1.2),
                                 hovertemplate=f"{day} %{{x|%H:%M}}: %{{y:.0f}} veh<extra></extra>"))
    if not forecast.empty:
        fig.add_trace(go.Scatter(x=forecast["clock"], y=forecast["p90"], mode="lines", line=dict(width=0),
                                 name="P90", showlegend=False, hovertemplate="P90 %{y:.0f}<extra></extra>"))
        fig.add_trace(go.Scatter(x=forecast["clock"], y=forecast["p10"], mode="lines", line=dict(width=0),
                                 fill="tonexty", fillcolor="rgba(31,95,168,0.18)", name="forecast P10–P90",
                                 hovertemplate="P10 %{y:.0f}<extra></extra>"))
        fig.add_trace(go.Scatter(x=forecast["clock"], y=forecast["p50"], mode="lines", name="forecast P50",
                                 line=dict(color="#1f5fa8", width=2.2),
                                 hovertemplate="P50 %{x|%H:%M}: %{y:.0f} veh<extra></extra>"))
    # Small multiples share the district chart's legend, so they spend their height on the data.
    _layout(fig, 320 if legend else 240, title=dict(text=title, x=0, font=dict(size=13)), showlegend=legend,
            legend=dict(orientation="h", y=-0.16, x=0), hovermode="x unified")
    fig.update_yaxes(title="vehicles / 15 min", rangemode="tozero")
    fig.update_xaxes(tickformat="%H:%M", dtick=2 * 3600 * 1000)
    return fig


def clock_on(day: dt.date, stamps: pd.Series) -> pd.Series:
    """Local timestamps moved onto one common day, so different dates share the x axis."""
    return pd.to_datetime([dt.datetime.combine(day, t.time()) for t in stamps])


class ChartSet:
    """Figures by key; `html(key)` inlines plotly.js with the first chart rendered, never again."""

    def __init__(self) -> None:
        self.figures: dict[str, go.Figure] = {}
        self._js_done = False

    def add(self, key: str, fig: go.Figure) -> str:
        self.figures[key] = fig
        return key

    def __contains__(self, key: str) -> bool:
        return key in self.figures

    def html(self, key: str) -> Markup:
        fig = self.figures[key]
        out = fig.to_html(full_html=False, include_plotlyjs=not self._js_done, config=CONFIG,
                          div_id=f"chart-{key}", default_width="100%", default_height=f"{fig.layout.height}px")
        self._js_done = True
        # Plotly's own output: figure data is JSON it escapes for embedding ("</" is written "<\/").
        return Markup(out)
