"""The catalog on disk: ``OUT/`` (e.g. ``R.parquet/``) is a Parquet dataset of part files
``part-00000.parquet``, ``part-00001.parquet``, … written as rows finish, each whole or not
at all (written beside under a hidden name, then renamed), and ``_catalog.json``, the
question they answer (command, template, options). ``pandas.read_parquet(OUT)`` reads the
finished rows at any moment — after a Ctrl-C or a kill too (names starting with ``.`` or
``_`` are not data to pyarrow). A run with the same OUT computes only the parts whose ids
have no row yet; a different question refuses the folder rather than mix answers.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Mapping, Sequence
from typing import Any

META = "_catalog.json"
PART = re.compile(r"^part-(\d+)\.parquet$")


class StoreError(ValueError):
    """An ``--out`` that cannot hold this catalog: ``field: problem``."""


def schema(cols: Sequence[tuple[str, str]]) -> Any:
    import pyarrow as pa

    types = {
        "string": pa.string(),
        "float64": pa.float64(),
        "int64": pa.int64(),
        "int8": pa.int8(),
        "bool": pa.bool_(),
    }
    return pa.schema([(name, types[t]) for name, t in cols])


class Store:
    """The part files of one catalog in the folder ``path``."""

    def __init__(self, path: str, question: Mapping[str, Any], cols: Sequence[tuple[str, str]]):
        self.path = os.fspath(path)
        self.schema = schema(cols)
        label = f"--out: {self.path}"
        if os.path.exists(self.path) and not os.path.isdir(self.path):
            raise StoreError(f"{label}: is a file; a catalog is a folder of part files")
        meta = os.path.join(self.path, META)
        if os.path.isdir(self.path) and os.listdir(self.path):
            if not os.path.isfile(meta):
                raise StoreError(
                    f"{label}: is a folder that is not a catalog (no {META}); give a new one"
                )
            with open(meta, encoding="utf-8") as f:
                held = json.load(f)
            if held != json.loads(json.dumps(question)):
                differ = sorted(k for k in {*held, *question} if held.get(k) != question.get(k))
                raise StoreError(
                    f"{label}: holds a catalog of another question ({', '.join(differ)} "
                    "differ); give a new --out or remove it"
                )
        else:
            try:
                os.makedirs(self.path, exist_ok=True)
                self._replace(meta, json.dumps(question, indent=1).encode())
            except OSError as e:
                raise StoreError(f"{label}: cannot write: {e.strerror or e}") from None

    def _files(self) -> list[tuple[int, str]]:
        found = [(int(m.group(1)), n) for n in os.listdir(self.path) if (m := PART.match(n))]
        return sorted(found)

    def _replace(self, target: str, data: bytes) -> None:
        tmp = os.path.join(os.path.dirname(target), f".{os.path.basename(target)}.tmp")
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, target)

    def ids(self) -> set[str]:
        """The ids that have a row."""
        import pyarrow.parquet as pq

        done: set[str] = set()
        for _, name in self._files():
            done.update(
                pq.read_table(os.path.join(self.path, name), columns=["id"])["id"].to_pylist()
            )
        return done

    def write(self, rows: list[dict]) -> None:
        """One more part file with ``rows`` (nothing when there are none)."""
        if not rows:
            return
        import pyarrow as pa
        import pyarrow.parquet as pq

        files = self._files()
        n = files[-1][0] + 1 if files else 0
        table = pa.Table.from_pylist(rows, schema=self.schema)
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink, compression="zstd")
        try:
            self._replace(
                os.path.join(self.path, f"part-{n:05d}.parquet"), sink.getvalue().to_pybytes()
            )
        except OSError as e:
            raise StoreError(f"--out: {self.path}: cannot write: {e.strerror or e}") from None

    def read(self) -> Any:
        """Every row, as a pandas DataFrame (the schema's columns when there are none)."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        tables = [
            pq.read_table(os.path.join(self.path, n), schema=self.schema) for _, n in self._files()
        ]
        table = pa.concat_tables(tables) if tables else self.schema.empty_table()
        import pandas as pd

        # Nullable integers and booleans (a failed row has none), not floats and objects.
        types = {
            pa.int64(): pd.Int64Dtype(),
            pa.int8(): pd.Int8Dtype(),
            pa.bool_(): pd.BooleanDtype(),
        }
        return table.to_pandas(types_mapper=types.get)
