"""Hypothesis strategies shared by the CLI and robustness tests."""

from __future__ import annotations

import math

from hypothesis import strategies as st

# The field names of every command's documents (and one that none has).
KEYS = [
    "fingers",
    "fourth",
    "alpha",
    "tau",
    "tau_min",
    "tau_max",
    "polygon",
    "edge",
    "t",
    "fourth_edge",
    "lambda",
    "margin",
    "samples",
    "mu",
    "contacts",
    "edges",
    "theta",
    "tau_t",
    "center_of_mass",
    "convention",
    "x",
]
keys = st.sampled_from(KEYS)

# Numbers from every corner of f64 (JSON has no NaN or infinity).
numbers = st.one_of(
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from([0.0, -0.0, 1e-300, 5e-324, 1e12, 1e13, 1.7976931348623157e308, math.pi]),
)

# Any JSON value: keys are mostly real field names so the values reach the validators.
json_values = st.recursive(
    st.one_of(st.none(), st.booleans(), numbers, st.text(max_size=8)),
    lambda children: st.one_of(
        st.lists(children, max_size=5),
        st.dictionaries(keys | st.text(max_size=10), children, max_size=6),
    ),
    max_leaves=30,
)
