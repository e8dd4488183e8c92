#!/usr/bin/env python3
"""Generate config/robot/strider.urdf from the geometry and masses below.

Inertias are computed from solid shapes (box, cylinder) about each link's
centre of mass, so the URDF never carries hand-typed or identity inertias.
Run:  python3 tools/robot/gen_urdf.py > config/robot/strider.urdf
Frames: x forward, y left, z up; joint zero = leg straight down, foot level.
docs/robot.md explains the numbers.
"""
import math

# ---- geometry (m) --------------------------------------------------------
HIP_Y = 0.10          # hip yaw axis lateral offset from base origin
HIP_YAW_Z = -0.05     # hip yaw joint below base origin
HIP_ROLL_Z = -0.03    # hip roll/pitch axes below the yaw joint
THIGH = 0.38          # hip pitch -> knee
SHANK = 0.38          # knee -> ankle
SOLE = 0.06           # ankle axis -> sole (contact sphere bottom)
L_TOE = 0.12          # ankle projection -> toe contact
L_HEEL = 0.08         # ankle projection -> heel contact
CONTACT_R = 0.02      # contact sphere radius

# ---- masses (kg): base 31 + 2 x 7 legs = 45 (legs 31 %) --------------------
M_BASE, M_YAW, M_ROLL, M_THIGH, M_SHANK, M_FOOT = 31.0, 1.0, 1.5, 2.5, 1.5, 0.5


def box(m, x, y, z):
    return (m / 12 * (y * y + z * z), m / 12 * (x * x + z * z), m / 12 * (x * x + y * y))


def cyl_z(m, r, h):
    ixx = m / 12 * (3 * r * r + h * h)
    return (ixx, ixx, m / 2 * r * r)


def inertial(m, com, I):
    return (f'    <inertial>\n      <origin xyz="{com[0]:.4f} {com[1]:.4f} {com[2]:.4f}" rpy="0 0 0"/>\n'
            f'      <mass value="{m:.4f}"/>\n'
            f'      <inertia ixx="{I[0]:.6f}" ixy="0" ixz="0" iyy="{I[1]:.6f}" iyz="0" izz="{I[2]:.6f}"/>\n'
            f'    </inertial>\n')


def visual_box(xyz, size):
    return (f'    <visual>\n      <origin xyz="{xyz[0]:.4f} {xyz[1]:.4f} {xyz[2]:.4f}"/>\n'
            f'      <geometry><box size="{size[0]:.4f} {size[1]:.4f} {size[2]:.4f}"/></geometry>\n    </visual>\n')


def visual_cyl(xyz, r, h):
    return (f'    <visual>\n      <origin xyz="{xyz[0]:.4f} {xyz[1]:.4f} {xyz[2]:.4f}"/>\n'
            f'      <geometry><cylinder radius="{r:.4f}" length="{h:.4f}"/></geometry>\n    </visual>\n')


def joint(name, parent, child, xyz, axis, lo, hi, effort, vel, damping=0.0):
    return (f'  <joint name="{name}" type="revolute">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
            f'    <origin xyz="{xyz[0]:.4f} {xyz[1]:.4f} {xyz[2]:.4f}" rpy="0 0 0"/>\n'
            f'    <axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>\n'
            f'    <limit lower="{lo:.4f}" upper="{hi:.4f}" effort="{effort:.1f}" velocity="{vel:.1f}"/>\n'
            f'    <dynamics damping="{damping}" friction="0"/>\n  </joint>\n')


def leg(side):
    s = 1.0 if side == 'l' else -1.0
    out = []
    # hip yaw link: rotary actuator housing, cylinder along z
    out.append(f'  <link name="{side}_hip_yaw_link">\n' + inertial(M_YAW, (0, 0, -0.015), cyl_z(M_YAW, 0.04, 0.06))
               + visual_cyl((0, 0, -0.015), 0.04, 0.06) + '  </link>\n')
    out.append(joint(f'{side}_hip_yaw', 'base', f'{side}_hip_yaw_link', (0, s * HIP_Y, HIP_YAW_Z), (0, 0, 1),
                     -0.5, 0.5, 80, 14))
    # hip roll link: roll cylinder + pitch cylinder mounts, a 0.10 m cube
    out.append(f'  <link name="{side}_hip_roll_link">\n' + inertial(M_ROLL, (0, 0, 0), box(M_ROLL, 0.10, 0.10, 0.10))
               + visual_box((0, 0, 0), (0.10, 0.10, 0.10)) + '  </link>\n')
    lo, hi = (-0.35, 0.5) if side == 'l' else (-0.5, 0.35)
    out.append(joint(f'{side}_hip_roll', f'{side}_hip_yaw_link', f'{side}_hip_roll_link', (0, 0, HIP_ROLL_Z),
                     (1, 0, 0), lo, hi, 250, 14))
    # thigh: knee cylinder sits high on the thigh, so the CoM is at 1/3 length
    out.append(f'  <link name="{side}_thigh">\n'
               + inertial(M_THIGH, (0, 0, -THIGH / 3), cyl_z(M_THIGH, 0.045, THIGH))
               + visual_cyl((0, 0, -THIGH / 2), 0.045, THIGH) + '  </link>\n')
    out.append(joint(f'{side}_hip_pitch', f'{side}_hip_roll_link', f'{side}_thigh', (0, 0, 0), (0, 1, 0),
                     -1.8, 0.8, 300, 14))
    # shank: steel tube, CoM at 0.4 of length
    out.append(f'  <link name="{side}_shank">\n'
               + inertial(M_SHANK, (0, 0, -0.4 * SHANK), cyl_z(M_SHANK, 0.03, SHANK))
               + visual_cyl((0, 0, -SHANK / 2), 0.03, SHANK) + '  </link>\n')
    out.append(joint(f'{side}_knee', f'{side}_thigh', f'{side}_shank', (0, 0, -THIGH), (0, 1, 0),
                     0.0, 2.4, 300, 14))
    # strip foot: passive ankle pitch with a small torque motor; toe + heel spheres
    foot_len = L_TOE + L_HEEL
    cz = -(SOLE - CONTACT_R)
    fc = ((L_TOE - L_HEEL) / 2, 0, cz)
    out.append(f'  <link name="{side}_foot">\n'
               + inertial(M_FOOT, fc, box(M_FOOT, foot_len, 0.05, 0.03))
               + visual_box(fc, (foot_len, 0.05, 0.03))
               + f'    <collision name="{side}_toe">\n      <origin xyz="{L_TOE:.4f} 0 {cz:.4f}"/>\n'
               + f'      <geometry><sphere radius="{CONTACT_R:.4f}"/></geometry>\n    </collision>\n'
               + f'    <collision name="{side}_heel">\n      <origin xyz="{-L_HEEL:.4f} 0 {cz:.4f}"/>\n'
               + f'      <geometry><sphere radius="{CONTACT_R:.4f}"/></geometry>\n    </collision>\n'
               + '  </link>\n')
    out.append(joint(f'{side}_ankle_pitch', f'{side}_shank', f'{side}_foot', (0, 0, -SHANK), (0, 1, 0),
                     -1.0, 1.0, 10, 20))
    return ''.join(out)


def main():
    bx, by, bz = 0.35, 0.40, 0.20
    base_com = (0, 0, 0.04)
    print('<?xml version="1.0"?>')
    print('<!-- strider: hydraulic 8-DOF biped. GENERATED by tools/robot/gen_urdf.py; edit that, not this. -->')
    print('<!-- Units SI. Frames: x forward, y left, z up. Zero pose: legs straight, feet level. -->')
    print('<robot name="strider">')
    print('  <mujoco>\n    <compiler discardvisual="true" fusestatic="false" balanceinertia="false" angle="radian"/>\n  </mujoco>')
    print('  <link name="base">\n' + inertial(M_BASE, base_com, box(M_BASE, bx, by, bz)).rstrip('\n'))
    print(visual_box((0, 0, base_com[2]), (bx, by, bz)).rstrip('\n'))
    # The base body collides with the floor (a fallen robot lies on it); only
    # the feet's toe/heel spheres touch the ground while walking.
    print(f'    <collision name="base_box">\n      <origin xyz="0 0 {base_com[2]:.4f}"/>\n'
          f'      <geometry><box size="{bx:.4f} {by:.4f} {bz:.4f}"/></geometry>\n    </collision>')
    print('  </link>')
    print(leg('l') + leg('r') + '</robot>')


if __name__ == '__main__':
    main()
