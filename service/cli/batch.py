"""``wallbuilder batch SITE... [--workers N] [--engine local|celery] [--out DIR] [--sweep K=V1,V2] [--force]``.

Exit status: 0 when every site succeeded, 1 when any failed (or the batch was interrupted),
2 for bad arguments or site files.
"""
from __future__ import annotations

import json
import math
import os
import time
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from motion.errors import WallbuilderError

PLAIN_PROGRESS_PERIOD = 60.0  # [s] between progress lines per site when the output is not a terminal



def _summary_table(rows: list[dict]) -> Table:
    table = Table(title="Batch summary")
    for col in ("site", "status", "bricks placed/planned", "stations", "sim time [s]", "bricks/h",
                "placement p95 [mm]", "faults", "peak RSS [MiB]"):
        table.add_column(col, justify="left" if col in ("site", "status") else "right")

    def f(v, fmt="{:.1f}"):
        return "–" if v is None else (fmt.format(v) if isinstance(v, float) else str(v))

    for r in sorted(rows, key=lambda r: r["key"]):
        status = r.get("status", "?")
        style = {"succeeded": "green", "failed": "red", "skipped": "cyan"}.get(status, "")
        err = r.get("error") or {}
        table.add_row(r["key"], f"[{style}]{status}[/]" + (f" {err.get('code')}" if err else ""),
                      f"{f(r.get('bricks_placed'))}/{f(r.get('bricks_planned'))}", f(r.get("stations")), f(r.get("sim_time_s")),
                      f(r.get("bricks_per_hour"), "{:.0f}"), f(r.get("placement_error_p95_mm"), "{:.2f}"),
                      f(r.get("faults")), f(r.get("peak_rss_mb"), "{:.0f}"))
    return table


def register(app: typer.Typer) -> None:
    @app.command("batch")
    def batch(
        sites: list[Path] = typer.Argument(..., help="site files (wallbuilder/site@1, JSON or YAML)"),
        workers: int = typer.Option(0, "--workers", "-w", help="parallel sites (0: one per core)"),
        engine: str = typer.Option("local", "--engine", help="local (processes here) or celery (the service's workers)"),
        out: Path = typer.Option(Path("out/batch"), "--out", "-o", help="output folder"),
        sweep: Optional[list[str]] = typer.Option(None, "--sweep", help="KEY=V1,V2,... (repeatable)"),
        force: bool = typer.Option(False, "--force", help="re-run sites already finished in --out"),
    ) -> None:
        """Plan and simulate whole building sites in parallel, with reports and a summary."""
        from service.batch.runner import INTERRUPT_EXIT_S, BatchRun, is_finished, run_batch
        from service.batch.site import SiteError, expand, parse_sweep
        from service.batch.summary import write_summary, write_sweep_plot

        console = Console()
        if engine not in ("local", "celery"):
            console.print(f"[red]error:[/] --engine: unknown engine {engine!r} (local or celery)")
            raise typer.Exit(2)
        if workers < 0:
            console.print("[red]error:[/] --workers: must be >= 0")
            raise typer.Exit(2)
        try:
            points = expand(sites, parse_sweep(sweep or []))
        except SiteError as exc:
            console.print(f"[red]error:[/] {exc}")
            raise typer.Exit(2)
        out.mkdir(parents=True, exist_ok=True)
        rows: dict[str, dict] = {}
        todo = []
        for p in points:
            if not force and is_finished(out, p):
                prev = json.loads((out / p.key / "result.json").read_text(encoding="utf-8"))
                from service.batch.summary import summary_row

                rows[p.key] = {**summary_row(prev), "status": "skipped"}
            else:
                todo.append(p)
        n_workers = workers or os.cpu_count() or 1
        if todo:
            console.print(f"{len(points)} site point(s): {len(todo)} to run, {len(points) - len(todo)} already "
                          f"finished; {min(n_workers, len(todo))} worker(s), engine {engine}")
        with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                      console=console, transient=False) as bar:
            overall = bar.add_task("[bold]all sites", total=len(points), completed=len(points) - len(todo))
            lines: dict[str, int] = {}

            said: dict[str, float] = {}

            def on_event(event) -> None:
                key, stage, done, total = event
                if key not in lines:
                    lines[key] = bar.add_task(f"  {key}: {stage}", total=None)
                bar.update(lines[key], description=f"  {key}: {stage}", completed=done,
                           total=total or None)
                # not a terminal (a log, CI): no live bar, so a plain line per site every minute
                now = time.monotonic()
                if not console.is_terminal and now - said.get(key, -math.inf) >= PLAIN_PROGRESS_PERIOD:
                    said[key] = now
                    pct = f" ({100.0 * done / total:.1f} % of the job)" if total else ""
                    console.print(f"{key}: {stage}{pct}", highlight=False)

            def on_done(outcome) -> None:
                bar.advance(overall)
                if outcome.key in lines:
                    bar.remove_task(lines.pop(outcome.key))
                row = dict(outcome.row)
                row["status"] = outcome.status
                if outcome.error:
                    row["error"] = {k: v for k, v in outcome.error.items() if k != "traceback"}
                    bar.console.print(f"[red]{outcome.key} failed:[/] {outcome.error.get('message')}")
                rows[outcome.key] = row

            try:
                run = (run_batch(todo, out, engine=engine, workers=min(n_workers, len(todo)), on_event=on_event,
                                 on_done=on_done, exit_after_interrupt_s=INTERRUPT_EXIT_S) if todo else BatchRun())
            except WallbuilderError as exc:  # the engine or its database cannot run the batch
                console.print(f"[red]error:[/] {exc}")
                raise typer.Exit(2)
        write_summary(list(rows.values()), out)
        if sweep:
            write_sweep_plot(list(rows.values()), out)
        console.print(_summary_table(list(rows.values())))
        console.print(f"results in {out}/ (summary.json, summary.csv)")
        run_interrupted = bool(todo) and run.interrupted
        if run_interrupted:
            console.print("[yellow]interrupted:[/] finished sites are kept; run again to resume")
        failed = [r for r in rows.values() if r.get("status") == "failed"]
        raise typer.Exit(1 if failed or run_interrupted else 0)
