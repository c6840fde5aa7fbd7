"""Per-upload importer options (issue 8: the material map and the DXF convention are
overridable per upload): multipart field ``options``, a JSON object, checked before parsing,
applied inside the CAD sandbox."""
from __future__ import annotations

import json

import pytest

from tests.service.conftest import DATA, auth

ROOM_DXF = (DATA / "cad" / "room.dxf").read_bytes()
ROOM_IFC = (DATA / "cad" / "room.ifc").read_bytes()


def _upload(api, name: str, data: bytes, options=None):
    form = {} if options is None else {"options": options if isinstance(options, str) else json.dumps(options)}
    return api.post("/v1/plans", files={"file": (name, data, "application/octet-stream")}, data=form,
                    headers=auth(api.key_a))


def test_options_reach_the_dxf_importer(api) -> None:
    assert _upload(api, "room.dxf", ROOM_DXF).status_code == 201
    r = _upload(api, "room.dxf", ROOM_DXF, {"wall_layer": "MAUERWERK"})
    assert r.status_code == 422
    assert r.json()["error"]["code"] == "no_wall_layer" and "MAUERWERK" in r.json()["error"]["message"]
    r = _upload(api, "room.dxf", ROOM_DXF, {"defaults": {"mortar": "m6"}})
    assert r.status_code == 201, r.text
    doc = api.get(f"/v1/plans/{r.json()['id']}", headers=auth(api.key_a)).json()["document"]
    assert doc["defaults"]["mortar"] == "m6"


def test_material_map_override_reaches_the_ifc_importer(api) -> None:
    r = _upload(api, "room.ifc", ROOM_IFC, {"material_map": {"*": "de-nf-240x115x71"}})
    # every wall is now a German NF brick in a 102.5 mm wall: the catalogue check refuses the bond
    assert r.status_code == 422, r.text
    assert "de-nf-240x115x71" in r.json()["error"]["message"]
    assert _upload(api, "room.ifc", ROOM_IFC, {"material_map": {"*": "uk-215x102.5x65"}}).status_code == 201


@pytest.mark.parametrize("options, path", [
    ("{not json", "options"),
    ("[1, 2]", "options"),
    ({"colour": "red"}, "options.colour"),
    ({"max_bytes": 10**12}, "options.max_bytes"),  # limits stay the service's
])
def test_bad_options_are_422_naming_the_field(api, options, path) -> None:
    r = _upload(api, "room.dxf", ROOM_DXF, options)
    assert r.status_code == 422, r.text
    assert r.json()["error"]["path"] == path
