"""service.jsonscan finds the top-level members of a JSON object chunk by chunk."""
from __future__ import annotations

import json

from hypothesis import given, settings, strategies as st

from service.jsonscan import find_member, member_spans

text = st.text(alphabet=st.sampled_from('ab"\\\\{}[],: \\n\\u00e9'), max_size=12)
values = st.recursive(st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | text,
                      lambda inner: st.lists(inner, max_size=4) | st.dictionaries(text, inner, max_size=4),
                      max_leaves=20)


@settings(max_examples=300, deadline=None)
@given(st.dictionaries(text, values, max_size=6), st.integers(1, 17), st.booleans())
def test_member_spans_match_the_parsed_object(doc, chunk, indent):
    raw = json.dumps(doc, indent=1 if indent else None, ensure_ascii=False).encode()
    spans = member_spans(raw[i:i + chunk] for i in range(0, len(raw), chunk))
    assert len(spans) == len(doc)
    for key, value in doc.items():
        span = find_member(spans, key, lambda s, e: raw[s:e])
        assert span is not None and json.loads(raw[span[0]:span[1]]) == value
    assert find_member(spans, "\x01absent", lambda s, e: raw[s:e]) is None
