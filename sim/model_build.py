"""Building the MuJoCo model's spec (MjSpec) from the robot description and the scene: the
floor, reflectors, obstacles, pallets and the placed wall's meshes; the platform, wheels,
steering, chassis and levelling; the arm's kinematic chain with its closed linkage, the
compliant transmissions' motor sides and the gripper. A mixin of :class:`sim.model.SimModel`
(its ``_build_spec`` runs at construction and at every recompile); see :mod:`sim.model` for
the tree and the choices. Units: SI; site frame.
"""
from __future__ import annotations

import math

import mujoco
import numpy as np

from sim.model_constants import *  # noqa: F403 (the modelling constants and joint names)
from sim.model_constants import _link_terms
from sim.scene import BRICK_RGBA, PALLET_RGBA, _mat_to_quat, box_mesh, quat_z
from sim.transmission import check_stable


class ModelSpecBuilder:
    """The MjSpec of :class:`sim.model.SimModel` (from its ``robot``, ``scene``, ``timestep``,
    ``batches``, ``pool_size`` and ``transmissions``)."""

    # ------------------------------------------------------------ building
    def _build_spec(self) -> mujoco.MjSpec:
        r = self.robot
        s = mujoco.MjSpec()
        s.modelname = r.name
        s.option.timestep = self.timestep
        s.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        if hasattr(mujoco.mjtDisableBit, "mjDSBL_ISLAND"):  # one kinematic tree: no island search
            s.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_ISLAND)
        s.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST  # implicit drive damping
        s.option.solver = mujoco.mjtSolver.mjSOL_CG  # a few equality rows: CG is the cheapest
        # no warm start: with 4 equality rows CG converges to the tolerance from the smooth
        # acceleration in as few iterations, and skipping the warm-start evaluation makes a
        # step ~8 % cheaper (same figures on garden-wall.json)
        s.option.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_WARMSTART)
        s.option.jacobian = mujoco.mjtJacobian.mjJAC_DENSE  # small model: dense is faster
        s.compiler.degree = False
        s.visual.global_.offwidth = 1280
        s.visual.global_.offheight = 960
        w = s.worldbody
        sc = self.scene
        cx, cy = sc.floor_center
        fz = float(sc.floor_z)  # [m] the floor's level: the robot, obstacles and pallets stand on it
        w.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, pos=[cx, cy, fz],
                   size=[sc.floor_half, sc.floor_half, 0.1], rgba=[0.8, 0.8, 0.78, 1])
        w.add_light(pos=[cx, cy, 15], dir=[0, 0, -1], type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
        for i, (x, y, z) in enumerate(np.asarray(sc.reflectors, dtype=float).reshape(-1, 3)):
            w.add_geom(name=f"reflector_{i}", type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                       pos=[x, y, (z + fz) / 2], size=[0.03, max(z - fz, 0.02) / 2, 0], rgba=[0.9, 0.9, 0.1, 1])
            w.add_site(name=f"reflector_{i}", pos=[x, y, z], size=[0.02, 0, 0])
        for i, (poly, height) in enumerate(sc.obstacles):
            self._add_prism(s, f"obstacle_{i}", poly, height, (0.4, 0.4, 0.45, 1.0))
        for i, p in enumerate(sc.pallets):
            w.add_geom(name=f"pallet_{i}", type=mujoco.mjtGeom.mjGEOM_BOX,
                       pos=[p.x, p.y, fz + p.deck[2] / 2], quat=quat_z(p.yaw),
                       size=[p.deck[0] / 2, p.deck[1] / 2, p.deck[2] / 2], rgba=PALLET_RGBA)
            self._add_pallet_mesh(s, i)
        for k in range(self.pool_size):
            w.add_geom(name=f"pool_{k}", type=mujoco.mjtGeom.mjGEOM_BOX,
                       pos=[0, 0, MODEL_HIDDEN_Z], size=[0.1, 0.05, 0.03], rgba=BRICK_RGBA)
        for b, _ in enumerate(self.batches):
            self._add_batch_mesh(s, b)
        self._add_robot(s)
        for g in s.geoms:  # laser ray casting sees the static scene only (sim.sensors)
            if g.name == "floor":
                g.group = 3
            elif g.name.startswith("reflector_"):
                g.group = 1
            elif g.parent.name != s.worldbody.name:
                g.group = 2
            else:
                g.group = 0
        return s

    def _add_prism(self, s, name, poly, height, rgba):
        poly = np.asarray(poly, dtype=float).reshape(-1, 2)
        n = len(poly)
        fz = float(self.scene.floor_z)
        verts = np.concatenate([np.c_[poly, np.full(n, fz)], np.c_[poly, np.full(n, fz + height)]])
        s.add_mesh(name=name, uservert=verts.ravel().tolist())  # convex hull of the prism
        s.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                             rgba=list(rgba), mass=0)

    def _add_pallet_mesh(self, s, i):
        p = self.scene.pallets[i]
        name = f"pallet_bricks_{i}"
        keep = p.slots[p.remaining]
        if len(keep) == 0:
            return
        v, f = box_mesh(keep, p.size)
        m = s.add_mesh(name=name, uservert=v.ravel().tolist(), userface=f.ravel().tolist())
        m.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
        s.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                             rgba=list(BRICK_RGBA), mass=0)

    def _add_batch_mesh(self, s, b):
        poses, sizes = self.batches[b]
        v, f = box_mesh(poses, sizes)
        name = f"wall_batch_{b}"
        m = s.add_mesh(name=name, uservert=v.ravel().tolist(), userface=f.ravel().tolist())
        m.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
        s.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name,
                             rgba=list(BRICK_RGBA), mass=0)

    def _add_robot(self, s):
        r = self.robot
        pf, lev, arm = r.platform, r.leveling, r.arm
        J = mujoco.mjtJoint
        G = mujoco.mjtGeom
        x0, y0, yaw0 = self.scene.start
        base = s.worldbody.add_body(name="base", pos=[0, 0, float(self.scene.floor_z)])  # on its floor
        base.add_joint(name="base_x", type=J.mjJNT_SLIDE, axis=[1, 0, 0], ref=0.0)
        base.add_joint(name="base_y", type=J.mjJNT_SLIDE, axis=[0, 1, 0])
        base.add_joint(name="base_yaw", type=J.mjJNT_HINGE, axis=[0, 0, 1])
        base.add_geom(type=G.mjGEOM_SPHERE, size=[0.01, 0, 0], mass=MODEL_SMALL_MASS,
                      rgba=[0, 0, 0, 0])
        m_total = pf.mass + sum(l.mass for l in r.arm_links) + r.gripper.mass
        # steering: a virtual axis (the common transmission), inertia from the description's
        # platform is not involved; a small disk keeps it well-conditioned
        steer = base.add_body(name="steering")
        steer.add_joint(name=pf.steering.name, type=J.mjJNT_HINGE, axis=[0, 0, 1],
                        range=[pf.steering.min - MODEL_HARDSTOP_MARGIN, pf.steering.max + MODEL_HARDSTOP_MARGIN], limited=mujoco.mjtLimited.mjLIMITED_TRUE)
        steer.add_geom(type=G.mjGEOM_CYLINDER, size=[0.05, 0.01, 0],
                       mass=MODEL_WHEEL_MASS_FRACTION * pf.mass, rgba=[0.2, 0.2, 0.2, 1])
        wheel_axes = {a.name: a for a in pf.drive_axes}
        for wspec, ax in zip(pf.driven_wheels, pf.drive_axes):
            wb = base.add_body(name=f"wheel_{wspec.name}", pos=[wspec.position[0], wspec.position[1], pf.wheel_radius])
            # the driven wheels carry the vehicle: reflected inertia of half the total mass
            wb.add_joint(name=ax.name, type=J.mjJNT_HINGE, axis=[0, 1, 0],
                         armature=0.5 * m_total * pf.wheel_radius ** 2)
            wb.add_geom(type=G.mjGEOM_CYLINDER, size=[pf.wheel_radius, pf.wheel_width / 2, 0],
                        quat=[math.cos(math.pi / 4), math.sin(math.pi / 4), 0, 0],
                        mass=MODEL_WHEEL_MASS_FRACTION * pf.mass, rgba=[0.1, 0.1, 0.1, 1])
        del wheel_axes
        for wspec in pf.wheels:
            if not wspec.driven:
                base.add_geom(type=G.mjGEOM_CYLINDER, size=[pf.wheel_radius, pf.wheel_width / 2, 0],
                              pos=[wspec.position[0], wspec.position[1], pf.wheel_radius],
                              quat=[math.cos(math.pi / 4), math.sin(math.pi / 4), 0, 0],
                              mass=MODEL_SMALL_MASS, rgba=[0.3, 0.3, 0.3, 1])
        # chassis: height, roll, pitch and the warp mode; the four jacks are tendons over them
        ch = base.add_body(name="chassis", pos=[0, 0, 0])
        ch.add_joint(name="lev_z", type=J.mjJNT_SLIDE, axis=[0, 0, 1])
        ch.add_joint(name="lev_roll", type=J.mjJNT_HINGE, axis=[1, 0, 0])
        ch.add_joint(name="lev_pitch", type=J.mjJNT_HINGE, axis=[0, 1, 0])
        ch.add_geom(name="deck", type=G.mjGEOM_BOX, pos=[0, 0, pf.height - 0.05],
                    size=[pf.length / 2, pf.width / 2, 0.05], rgba=[0.15, 0.35, 0.6, 1], mass=0)
        ch.add_geom(type=G.mjGEOM_BOX, pos=[0, 0, (pf.height - 0.1) / 2 + 0.12],
                    size=[pf.length / 2 - 0.1, pf.width / 2 - 0.1, (pf.height - 0.1 - 0.12) / 2],
                    rgba=[0.2, 0.2, 0.25, 1], mass=0)
        ch.add_site(name="platform", pos=[0, 0, 0])
        ch.add_site(name="laser", pos=list(r.sensors.laser.mount), size=[0.04, 0, 0], rgba=[1, 0, 0, 1])
        for inc in lev.inclinometers:
            ch.add_site(name=inc.name, pos=list(inc.position), size=[0.02, 0, 0])
        ch.mass = pf.mass
        ch.ipos = list(pf.com)
        ch.inertia = list(pf.inertia)
        ch.explicitinertial = True
        warp = ch.add_body(name="chassis_warp")
        warp.add_joint(name="lev_warp", type=J.mjJNT_SLIDE, axis=[0, 0, 1],
                       armature=MODEL_WARP_MASS_FRACTION * pf.mass,
                       stiffness=MODEL_WARP_MASS_FRACTION * pf.mass * (2 * math.pi * MODEL_WARP_FREQ) ** 2,
                       damping=2 * MODEL_WARP_MASS_FRACTION * pf.mass * 2 * math.pi * MODEL_WARP_FREQ)
        warp.mass = MODEL_SMALL_MASS
        warp.inertia = [1e-6] * 3
        warp.explicitinertial = True
        for name, (px, py) in zip(lev.names, lev.positions):
            ch.add_geom(type=G.mjGEOM_CYLINDER, size=[0.04, 0.06, 0], pos=[px, py, 0.06],
                        mass=0, rgba=[0.6, 0.6, 0.6, 1])
        self._add_arm(s, ch)
        # --- equalities: levelling tendons, parallelogram, C closure, wrist transmission, locks
        lim4 = arm.joint_limits[3]
        for name, (px, py), w in zip(lev.names, lev.positions, self._warp_signs()):
            t = s.add_tendon(name=f"lev_{name}")
            t.wrap_joint("lev_z", 1.0)
            t.wrap_joint("lev_roll", float(py))
            t.wrap_joint("lev_pitch", float(-px))
            t.wrap_joint("lev_warp", float(w))
        e = s.add_equality(name="eq_parallelogram", type=mujoco.mjtEq.mjEQ_JOINT,
                           name1="link_D", name2="link_E")
        e.data[:5] = [0, 1, 0, 0, 0]
        e.solref, e.solimp = list(MODEL_EQ_SOLREF), list(MODEL_EQ_SOLIMP)
        e = s.add_equality(name="eq_closure_C", type=mujoco.mjtEq.mjEQ_CONNECT,
                           name1="C_link", name2="C_drive", objtype=mujoco.mjtObj.mjOBJ_SITE)
        e.solref, e.solimp = list(MODEL_EQ_SOLREF), list(MODEL_EQ_SOLIMP)
        t = s.add_tendon(name="theta4")
        t.wrap_joint("theta4_link", 1.0)
        t.wrap_joint("link_O", -2.0)
        t.wrap_joint("link_E", -2.0)
        t.limited = mujoco.mjtLimited.mjLIMITED_TRUE
        t.range = [lim4[0] - MODEL_HARDSTOP_MARGIN, lim4[1] + MODEL_HARDSTOP_MARGIN]
        # --- motor rotors reflected through the gears / screws (armature); a compliant arm axis
        # gets a motor joint of its own, tied to the link side by the transmission's spring,
        # damper and dead band (sim.transmission)
        arm_names = [a.name for a in r.arm_axes]
        for ax in self.axis_specs():
            arm_j = self.reflected_inertia(ax)
            tr = self.transmissions.get(ax.name)
            if tr is not None:
                check_stable(tr, arm_j, self.timestep, arm_names.index(ax.name))
                mb = ch.add_body(name=f"motor_{ax.name}")
                mb.mass = MODEL_SMALL_MASS
                mb.inertia = [1e-6] * 3
                mb.explicitinertial = True
                mb.add_joint(name=f"motor_{ax.name}", axis=[0, 0, 1], armature=arm_j,
                             type=mujoco.mjtJoint.mjJNT_SLIDE if ax.kind == "prismatic"
                             else mujoco.mjtJoint.mjJNT_HINGE)
                t = s.add_tendon(name=f"trans_{ax.name}")
                for jn, c in _link_terms(ax.name):
                    t.wrap_joint(jn, c)
                t.wrap_joint(f"motor_{ax.name}", -1.0)
                t.stiffness = [tr.stiffness, 0.0, 0.0]  # MuJoCo 4: polynomial coefficients, linear only
                t.damping = [tr.damping, 0.0, 0.0]
                t.springlength = [-0.5 * tr.backlash, 0.5 * tr.backlash]
            elif ax.name == "theta4" or ax.name.startswith("lev_"):
                s.tendon(ax.name).armature = arm_j
            else:
                jnt = s.joint(ax.name)
                jnt.armature = jnt.armature + arm_j
        # --- base velocity actuators (traction from the wheels, see sim.plant)
        for j in BASE_JOINTS:
            kv = MODEL_BASE_KV_PER_KG * (m_total if j != "base_yaw" else float(sum(pf.inertia)) / 2)
            a = s.add_actuator(name=f"traction_{j}", target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT)
            a.set_to_velocity(kv=kv)
        # --- drive actuators: the converters' PI speed loops (sim.drives), two actuators per axis:
        # drive_<axis>   P part:  kp (u - qd)             (velocity feedback: implicit in MuJoCo)
        # drivei_<axis>  I part:  ki (integral(u) - q)    (integrator dynamics, act = integral(u))
        # both fed the same (delayed) speed reference u; the joint's (or tendon's) actfrcrange
        # clamps their sum to the torque limit.
        for part in ("P", "I"):
            for name in self.axis_names:
                dr = self.drive_params.get(name)
                a = s.add_actuator(name=f"drive_{name}" if part == "P" else f"drivei_{name}", target=name)
                if name in self.transmissions:
                    a.target = f"motor_{name}"
                a.trntype = (mujoco.mjtTrn.mjTRN_TENDON if self._drive_on_tendon(name)
                             else mujoco.mjtTrn.mjTRN_JOINT)
                a.gaintype = mujoco.mjtGain.mjGAIN_FIXED
                a.biastype = mujoco.mjtBias.mjBIAS_AFFINE
                kp, ki = (dr.kp, dr.ki) if dr is not None else (1e-6, 1e-6)
                if part == "P":
                    a.gainprm[0] = kp
                    a.biasprm[:3] = [0.0, 0.0, -kp]
                else:
                    a.dyntype = mujoco.mjtDyn.mjDYN_INTEGRATOR
                    a.gainprm[0] = ki
                    a.biasprm[:3] = [0.0, -ki, 0.0]
                if dr is not None and dr.delay > 0:
                    a.delay = dr.delay
                    a.nsample = int(math.ceil(dr.delay / self.timestep)) + 2
        for name in self.axis_names:
            dr = self.drive_params.get(name)
            if dr is None:
                continue
            el = (s.tendon(name) if self._drive_on_tendon(name) else
                  s.joint(f"motor_{name}" if name in self.transmissions else name))
            el.actfrclimited = mujoco.mjtLimited.mjLIMITED_TRUE
            el.actfrcrange = [-dr.tau_max, dr.tau_max]

    def _add_arm(self, s, chassis):
        r = self.robot
        arm = r.arm
        J = mujoco.mjtJoint
        G = mujoco.mjtGeom
        links = {l.name: l for l in r.arm_links}
        lim = arm.joint_limits
        bx, by, bz, byaw = r.platform.arm_base
        lt = mujoco.mjtLimited.mjLIMITED_TRUE
        lim = lim + np.array([-MODEL_HARDSTOP_MARGIN, MODEL_HARDSTOP_MARGIN])

        def inertial(body, lname, along=(1.0, 0.0, 0.0)):
            spec = links.get(lname)
            if spec is None:
                body.mass = MODEL_SMALL_MASS
                body.inertia = [1e-5] * 3
            else:
                body.mass = spec.mass
                body.ipos = [spec.com * along[0], spec.com * along[1], spec.com * along[2]]
                body.inertia = list(spec.inertia)
            body.explicitinertial = True

        col = chassis.add_body(name="column", pos=[bx, by, bz], quat=quat_z(byaw))
        col.add_joint(name="theta1", type=J.mjJNT_HINGE, axis=[0, 0, 1], range=list(lim[0]), limited=lt)
        col.add_geom(type=G.mjGEOM_CYLINDER, size=[0.12, arm.pivot_z / 2, 0], pos=[0, 0, arm.pivot_z / 2],
                     rgba=[0.9, 0.55, 0.1, 1], mass=0)
        inertial(col, "column", (0.0, 0.0, 1.0))
        O = [arm.pivot_r, 0.0, arm.pivot_z]
        car = col.add_body(name="carriage", pos=O)
        car.add_joint(name="d2", type=J.mjJNT_SLIDE, axis=[0, 0, 1], range=list(lim[1]), limited=lt)
        car.add_geom(type=G.mjGEOM_BOX, size=[0.05, 0.08, 0.05], rgba=[0.3, 0.3, 0.3, 1], mass=0)
        inertial(car, "slide_d2", (0.0, 0.0, 0.0))
        sl = car.add_body(name="slider")
        sl.add_joint(name="d3", type=J.mjJNT_SLIDE, axis=[1, 0, 0], range=list(lim[2]), limited=lt)
        sl.add_geom(type=G.mjGEOM_BOX, size=[0.03, 0.05, 0.03], rgba=[0.3, 0.3, 0.3, 1], mass=0)
        sl.add_site(name="C_drive")
        inertial(sl, "slide_d3", (0.0, 0.0, 0.0))
        l, L = arm.l, arm.L
        axis_mw = [0, -1, 0]  # positive angle = positive elevation in the arm plane
        oe = col.add_body(name="link_OE", pos=O)
        oe.add_joint(name="link_O", type=J.mjJNT_HINGE, axis=axis_mw)
        oe.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, l + L, 0, 0], size=[0.03, 0, 0],
                    rgba=[0.95, 0.6, 0.1, 1], mass=0)
        inertial(oe, "link_OE")
        dc = oe.add_body(name="link_DC", pos=[l, 0, 0])
        dc.add_joint(name="link_D", type=J.mjJNT_HINGE, axis=axis_mw)
        dc.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, l, 0, 0], size=[0.025, 0, 0],
                    rgba=[0.95, 0.6, 0.1, 1], mass=0)
        dc.add_site(name="C_link", pos=[l, 0, 0])
        # link CF (parallel to DE) rides with DC for its mass; it is the joint equality D = E
        inertial(dc, "link_DC")
        eg = oe.add_body(name="link_EG", pos=[l + L, 0, 0])
        eg.add_joint(name="link_E", type=J.mjJNT_HINGE, axis=axis_mw)
        eg.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, l + L, 0, 0], size=[0.03, 0, 0],
                    rgba=[0.95, 0.6, 0.1, 1], mass=0)
        inertial(eg, "link_EG")
        cf = links.get("link_CF")
        if cf is not None and "link_EG" in links:  # CF's mass lumped on EG at F (EF = l)
            me = links["link_EG"]
            mt = me.mass + cf.mass
            eg.mass = mt
            eg.ipos = [(me.mass * me.com + cf.mass * l) / mt, 0, 0]
            eg.inertia = [me.inertia[0] + cf.inertia[0], me.inertia[1] + cf.inertia[1],
                          me.inertia[2] + cf.inertia[2]]
        # the pitch joint sits on link EG; the pitch motor drives it through a transmission
        # across the linkage, so the axis theta4 is the tendon theta4_link - 2 q(O) - 2 q(E)
        wr = eg.add_body(name="wrist", pos=[l + L, 0, 0])
        wr.add_joint(name="theta4_link", type=J.mjJNT_HINGE, axis=[0, 1, 0])
        wr.add_geom(type=G.mjGEOM_CAPSULE, fromto=[0, 0, 0, arm.wrist_d, 0, 0], size=[0.04, 0, 0],
                    rgba=[0.3, 0.3, 0.35, 1], mass=0)
        inertial(wr, "wrist_pitch")
        fl = wr.add_body(name="flange", pos=[arm.wrist_d, 0, 0], quat=[0, 1, 0, 0])  # Rx(pi)
        fl.add_joint(name="theta5", type=J.mjJNT_HINGE, axis=[1, 0, 0], range=list(lim[4]), limited=lt)
        inertial(fl, "wrist_roll")
        g, ts, ta = arm.tool_offset
        gr = fl.add_body(name="gripper")
        gr.mass = r.gripper.mass
        gr.ipos = [0.5 * g, 0, 0]
        gr.inertia = [0.05, 0.05, 0.05]
        gr.explicitinertial = True
        fw = r.gripper.finger_length
        gr.add_geom(type=G.mjGEOM_BOX, size=[0.02, 0.06, 0.15], pos=[max(g - fw, 0.02), 0, 0],
                    rgba=[0.25, 0.25, 0.25, 1], mass=0)
        for side in (-1, 1):
            gr.add_geom(name=f"jaw_{'ab'[side > 0]}", type=G.mjGEOM_BOX, size=[fw / 2, 0.08, 0.01],
                        pos=[g - fw / 2, 0, side * 0.06], rgba=[0.25, 0.25, 0.25, 1], mass=0)
        gr.add_site(name="tool", pos=[g, ts, ta], size=[0.01, 0, 0], rgba=[0, 1, 0, 1])
        from motion.arm import BRICK_FROM_TOOL
        hb = gr.add_body(name="hand_brick", pos=[g, ts, ta], quat=_mat_to_quat(BRICK_FROM_TOOL[:3, :3]))
        hb.mass = MODEL_SMALL_MASS
        hb.inertia = [1e-6] * 3
        hb.explicitinertial = True
        hb.add_geom(name="hand_brick", type=G.mjGEOM_BOX, size=[0.1075, 0.05125, 0.0325],
                    rgba=[BRICK_RGBA[0], BRICK_RGBA[1], BRICK_RGBA[2], 0.0], mass=0)
