"""``grasp2d catalog INPUT --out R.parquet``: the subcommand's arguments and its run. Only
argparse is imported with the command line; Dask, pandas and pyarrow when a catalog runs."""

from __future__ import annotations

import argparse
import sys
from typing import Any

HELP = "one question (a template document) over many parts: a folder, glob, .jsonl or .parquet"


def add_parser(sub: Any) -> None:
    """Add ``catalog`` to the subparsers ``sub`` of the command line."""
    from grasp2d._catalog import COMMANDS, DEFAULT_TIME_LIMIT

    p = sub.add_parser(
        "catalog",
        help=HELP,
        description=HELP + " (docs/catalog.md). One row "
        "per part; a bad part is a row with its error; exit 0 with a summary.",
    )
    p.add_argument(
        "input",
        metavar="INPUT",
        help="a folder or glob of outline files (.svg, .dxf, "
        ".wkt, .geojson, .json, images), a .jsonl file of documents, or a "
        "(Geo)Parquet table with a geometry column",
    )
    p.add_argument(
        "--out",
        metavar="DIR",
        required=True,
        help="the result: a folder of Parquet "
        "part files (e.g. R.parquet), written as rows finish; run again with the "
        "same DIR to compute only the parts that have no row yet",
    )
    p.add_argument(
        "--doc",
        metavar="FILE",
        help="the template document (JSON); each part's "
        "polygon is put in as its `polygon`; default {}: the command's defaults",
    )
    p.add_argument(
        "--command",
        default="synthesize",
        choices=COMMANDS,
        help="the question (default synthesize)",
    )
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on the Dask cluster at ADDRESS (tcp://host:8786) instead of a local one",
    )
    p.add_argument(
        "--workers", type=int, metavar="N", help="local worker processes (default: one per core)"
    )
    p.add_argument(
        "--memory-limit",
        default="auto",
        metavar="BYTES",
        help="memory of each local worker, as Dask reads it (2GB; default auto: the memory shared)",
    )
    p.add_argument(
        "--time-limit",
        type=float,
        default=DEFAULT_TIME_LIMIT,
        metavar="S",
        help="seconds a part may run, every command (default "
        f"{DEFAULT_TIME_LIMIT:g}); a part past it is stopped, a status-1 row. Synthesize: "
        "the time_limit of a document that sets none (its search stops there with its best "
        "grasp), stopped only past that plus 10%% + 5 s",
    )
    p.add_argument(
        "--simplify",
        type=float,
        metavar="TOL",
        help="simplify each polygon first "
        "(grasp2d polygon's simplify: Douglas-Peucker within TOL, file units)",
    )
    p.add_argument(
        "--geometry", metavar="COLUMN", help="a table's geometry column (default geometry)"
    )
    p.add_argument(
        "--id", metavar="COLUMN", help="a table's id column (default id, else the row number)"
    )
    p.add_argument(
        "--partition-rows",
        type=int,
        default=1000,
        metavar="N",
        help="rows per part file (default 1000; also written every 10 s)",
    )
    p.add_argument(
        "--batch",
        type=int,
        metavar="N",
        help="parts per Dask task (default: up to 16, enough for 8 tasks a worker)",
    )
    p.add_argument(
        "--report",
        metavar="FILE",
        help="also write an HTML page of the catalog: "
        "distributions, the best and worst parts' figures",
    )
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """The subcommand: the catalog, its summary on stderr, the report if asked."""
    from grasp2d._catalog import CatalogError, catalog
    from grasp2d._messages import InputError, printable

    def say(line: str) -> None:
        print(f"grasp2d: {printable(line)}", file=sys.stderr, flush=True)

    try:
        table = catalog(
            args.input,
            args.doc,
            command=args.command,
            out=args.out,
            scheduler=args.scheduler,
            workers=args.workers,
            memory_limit=args.memory_limit,
            time_limit=args.time_limit,
            simplify=args.simplify,
            geometry=args.geometry,
            id=args.id,
            partition_rows=args.partition_rows,
            batch=args.batch,
            summary=say,
        )
        if args.report:
            from grasp2d._catalog.report import write_report

            write_report(table, args.report, command=args.command)
            say(f"catalog: report in {args.report}")
    except CatalogError as e:
        raise InputError(str(e)) from None
    except KeyboardInterrupt:
        say(
            f"catalog: interrupted; the finished rows are in {args.out}: run the same command "
            "again to complete it"
        )
        return 130  # the command line's EXIT_INTERRUPTED, said in the line above
    return 0
