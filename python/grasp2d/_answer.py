"""Read-only answer objects: attribute access over a JSON answer, plus ``to_dict()``."""

from __future__ import annotations

import copy
from collections.abc import Iterator, Mapping
from typing import Any


def wrap(value: Any) -> Any:
    """Wrap JSON objects (dicts) in :class:`Answer`, recursively through lists."""
    if isinstance(value, dict):
        return Answer._of(value)
    if isinstance(value, list):
        return [wrap(v) for v in value]
    return value


class Answer(Mapping):
    """One answer of grasp2d: the JSON answer with attribute access.

    Fields are read as attributes (``answer.quality``) or keys (``answer["quality"]``);
    nested objects are Answers too. The object is read-only; :meth:`to_dict` returns a
    fresh copy of the plain JSON data, equal to what the command line prints.

    >>> a = Answer({"quality": 0.1, "internal_bounds": [{"fingers": [1, 2], "value": 0.2}]})
    >>> a.quality, a.internal_bounds[0].value
    (0.1, 0.2)
    >>> a.to_dict()["internal_bounds"][0]["fingers"]
    [1, 2]
    """

    __slots__ = ("_data",)

    def __init__(self, data: Mapping[str, Any]):
        object.__setattr__(self, "_data", dict(data))

    @classmethod
    def _of(cls, data: dict[str, Any]) -> Answer:
        """An Answer holding ``data`` itself (no copy): an answer's own, fresh dict."""
        answer = cls.__new__(cls)
        object.__setattr__(answer, "_data", data)
        return answer

    def __getattr__(self, name: str) -> Any:
        try:
            return wrap(self._data[name])
        except KeyError:
            raise AttributeError(
                f"this answer has no field {name!r}; fields: {', '.join(self._data)}"
            ) from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("grasp2d answers are read-only; use to_dict() for a mutable copy")

    def __delattr__(self, name: str) -> None:
        raise AttributeError("grasp2d answers are read-only; use to_dict() for a mutable copy")

    def __getitem__(self, key: str) -> Any:
        return wrap(self._data[key])

    def __iter__(self) -> Iterator[str]:
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(self._data))

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Answer):
            return self._data == other._data
        if isinstance(other, Mapping):
            return self._data == dict(other)
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        fields = ", ".join(f"{k}={v!r}" for k, v in self._data.items())
        return f"Answer({fields})"

    def to_dict(self) -> dict[str, Any]:
        """A deep copy of the answer as plain JSON data (dicts, lists, numbers, None)."""
        return copy.deepcopy(self._data)
