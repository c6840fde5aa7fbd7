"""Small IFC models written with ``ifcopenshell.api`` for the import tests (issue 14).

:class:`Model` builds a project with storeys and walls, each wall given by its axis (site frame,
metres), height and a build-up: a list of (material name, thickness [m]) layers laid from the
reference line (the axis) to the wall's left (``offset`` moves the build-up's start across).
Units are metres unless ``units="mm"``; ``origin`` places the building far away.
"""
from __future__ import annotations

import math

import numpy as np


def rot_z(yaw: float, t=(0.0, 0.0, 0.0)) -> np.ndarray:
    m = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:3, 3] = t
    return m


class Model:
    def __init__(self, units: str = "m", origin=(0.0, 0.0, 0.0)) -> None:
        import ifcopenshell.api
        import ifcopenshell.api.project

        self.run = ifcopenshell.api.run
        self.f = ifcopenshell.api.project.create_file(version="IFC4")
        self.k = 1000.0 if units == "mm" else 1.0  # file units per metre
        f, run = self.f, self.run
        project = run("root.create_entity", f, ifc_class="IfcProject", name="test")
        lu = run("unit.add_si_unit", f, unit_type="LENGTHUNIT", prefix="MILLI" if units == "mm" else None)
        run("unit.assign_unit", f, units=[lu])
        model = run("context.add_context", f, context_type="Model")
        self.body = run("context.add_context", f, context_type="Model", context_identifier="Body",
                        target_view="MODEL_VIEW", parent=model)
        self.axis = run("context.add_context", f, context_type="Model", context_identifier="Axis",
                        target_view="GRAPH_VIEW", parent=model)
        site = run("root.create_entity", f, ifc_class="IfcSite", name="Site")
        self.building = run("root.create_entity", f, ifc_class="IfcBuilding", name="Building")
        run("aggregate.assign_object", f, products=[site], relating_object=project)
        run("aggregate.assign_object", f, products=[self.building], relating_object=site)
        run("geometry.edit_object_placement", f, product=site, matrix=np.eye(4))
        m = np.eye(4)
        m[:3, 3] = np.asarray(origin, float) * self.k
        run("geometry.edit_object_placement", f, product=self.building, matrix=m, is_si=False)
        self.origin = np.asarray(origin, float)
        self.storeys: dict[str, object] = {}
        self.materials: dict[str, object] = {}

    def storey(self, name: str, z: float):
        if name not in self.storeys:
            st = self.run("root.create_entity", self.f, ifc_class="IfcBuildingStorey", name=name)
            self.run("aggregate.assign_object", self.f, products=[st], relating_object=self.building)
            m = np.eye(4)
            m[:3, 3] = (self.origin + (0, 0, z)) * self.k
            self.run("geometry.edit_object_placement", self.f, product=st, matrix=m, is_si=False)
            st.Elevation = z * self.k
            self.storeys[name] = st
        return self.storeys[name]

    def material(self, name: str):
        if name not in self.materials:
            self.materials[name] = self.run("material.add_material", self.f, name=name)
        return self.materials[name]

    def wall(self, name: str, start, end, height: float, layers, *, storey: str = "Ground", z: float = 0.0,
             offset: float | None = None):
        """A wall on ``storey`` (at ``z``) from ``start`` to ``end`` (site x, y [m]) with the
        build-up ``layers`` [(material, thickness m)], centred on the axis unless ``offset``."""
        f, run, k = self.f, self.run, self.k
        st = self.storey(storey, z)
        start, end = np.asarray(start, float), np.asarray(end, float)
        d = end - start
        length = float(np.hypot(*d))
        yaw = math.atan2(d[1], d[0])
        total = sum(t for _, t in layers)
        off = -total / 2 if offset is None else offset
        wall = run("root.create_entity", f, ifc_class="IfcWall", name=name, predefined_type="STANDARD")
        run("spatial.assign_container", f, products=[wall], relating_structure=st)
        m = rot_z(yaw, (*(self.origin[:2] + start), self.origin[2] + z))
        m[:3, 3] *= k
        run("geometry.edit_object_placement", f, product=wall, matrix=m, is_si=False)
        run("geometry.assign_representation", f, product=wall, representation=run(
            "geometry.add_axis_representation", f, context=self.axis, axis=[(0.0, 0.0), (length * k, 0.0)]))
        run("geometry.assign_representation", f, product=wall, representation=run(
            "geometry.add_wall_representation", f, context=self.body, length=length, height=height,
            thickness=total, offset=off))
        if layers:
            lset = run("material.add_material_set", f, name=f"{name} build-up", set_type="IfcMaterialLayerSet")
            for mat, t in layers:
                layer = run("material.add_layer", f, layer_set=lset, material=self.material(mat))
                run("material.edit_layer", f, layer=layer, attributes={"LayerThickness": t * k})
            run("material.assign_material", f, products=[wall], type="IfcMaterialLayerSetUsage", material=lset)
            import ifcopenshell.util.element

            usage = ifcopenshell.util.element.get_material(wall)
            usage.OffsetFromReferenceLine = off * k
        return wall

    def clip_top(self, wall, point, normal):
        """Clip the wall's body by the half space above the plane through ``point`` (wall
        local coordinates [m]) with upward ``normal`` (a gable or a sloped top)."""
        f = self.f
        body = next(r for r in wall.Representation.Representations if r.RepresentationIdentifier == "Body")
        n = np.asarray(normal, float) / np.linalg.norm(normal)
        ref = np.cross(n, [0.0, 1.0, 0.0]) if abs(n[1]) < 0.9 else np.array([1.0, 0.0, 0.0])
        plane = f.createIfcPlane(f.createIfcAxis2Placement3D(
            f.createIfcCartesianPoint(tuple(float(c) * self.k for c in point)),
            f.createIfcDirection(tuple(float(c) for c in n)), f.createIfcDirection(tuple(float(c) for c in ref))))
        half = f.createIfcHalfSpaceSolid(plane, False)
        body.Items = [f.createIfcBooleanClippingResult("DIFFERENCE", body.Items[0], half)]
        body.RepresentationType = "Clipping"

    def bytes(self) -> bytes:
        return self.f.to_string().encode()
