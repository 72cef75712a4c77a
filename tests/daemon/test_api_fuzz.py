"""Whatever a client posts, the answer is JSON with 202 or a 4xx, and the daemon stays healthy."""

from __future__ import annotations

import http.client
import json

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

json_values = st.recursive(st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(),
                           lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner,
                                                                                        max_size=4),
                           max_leaves=12)
bodies = st.one_of(
    st.binary(max_size=300),
    json_values.map(lambda v: json.dumps(v).encode()),
    st.dictionaries(st.sampled_from(["text", "Text", "query", "turn_id"]), json_values, max_size=3)
    .map(lambda d: json.dumps(d).encode()),
    st.text(max_size=5000).map(lambda t: json.dumps({"text": t}).encode()),
)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(body=bodies, content_type=st.sampled_from(["application/json", "text/plain", "application/json; charset=utf-8"]))
def test_any_body_gets_json_202_or_4xx(make_daemon_once, body, content_type):
    daemon, client = make_daemon_once
    conn = http.client.HTTPConnection("127.0.0.1", daemon.server.bound.port, timeout=5)
    conn.request("POST", "/v1/utterances", body=body, headers={"Content-Type": content_type})
    response = conn.getresponse()
    payload = json.loads(response.read())
    conn.close()
    assert response.status == 202 or 400 <= response.status < 500, (response.status, payload)
    assert ("turn_id" in payload) if response.status == 202 else isinstance(payload["error"], str)
    assert client.health()[0] == 200
