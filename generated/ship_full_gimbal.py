# gimbalsym-artefact model=ship_full_gimbal gimbalsym=0.1.0 casadi=3.8
# DO NOT EDIT: regenerate with `gimbalsym regenerate ship_full_gimbal`
# source-sha256: 9326db6ae37119458511c58643f0a01eac53bc035810bcc0e276dfbd6691d1f3
# content-sha256: 60290fc75982b6f9f00c35f80f8361e2cae182739134e23bfd28e0aea398346c
"""Generated CasADi artefact of model 'ship_full_gimbal': ship rigid body + the two full_gimbal bodies in one Lagrangian, wave-driven.

Produced from derivations/ship_full_gimbal.py by gimbalsym's code generator; the
equations in readable form are in ship_full_gimbal.md next to this file.
"""

from gimbalsym.numeric.runtime import (  # noqa: F401
    acos, asin, atan, atan2, cos, exp, log, pi, sign, sin, smooth_sign, sqrt, tan, tanh,
)

METADATA = {'name': 'ship_full_gimbal',
 'description': 'ship rigid body + the two full_gimbal bodies in one Lagrangian, wave-driven',
 'coordinates': ['z_s', 'phi_s', 'theta_s', 'theta_p', 'phi_p'],
 'inputs': [{'name': 'F3', 'unit': 'N', 'description': 'wave excitation heave force'},
            {'name': 'F4',
             'unit': 'N*m',
             'description': "wave excitation roll moment about the ship's CG"},
            {'name': 'F5',
             'unit': 'N*m',
             'description': "wave excitation pitch moment about the ship's CG"}],
 'parameters': [{'name': 'I44',
                 'unit': 'kg*m^2',
                 'description': 'roll inertia of the complete ship about its CG',
                 'default': 1.1767445,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'I55',
                 'unit': 'kg*m^2',
                 'description': 'pitch inertia of the complete ship about its CG',
                 'default': 7.6421045,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'I66',
                 'unit': 'kg*m^2',
                 'description': 'yaw inertia of the complete ship about its CG (enters at '
                                'second order only)',
                 'default': 7.6421045,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'Ixx_outer',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component xx of the outer gimbal body about '
                                'its CG (own axes)',
                 'default': 2.8031224292702714e-05,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'Ixx_pend',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component xx of the pendulum body about its CG '
                                '(own axes)',
                 'default': 0.006661956585666012,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'Iyy_outer',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component yy of the outer gimbal body about '
                                'its CG (own axes)',
                 'default': 2.8031224292702714e-05,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'Iyy_pend',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component yy of the pendulum body about its CG '
                                '(own axes)',
                 'default': 0.006661956585666012,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'Izz_outer',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component zz of the outer gimbal body about '
                                'its CG (own axes)',
                 'default': 2.8031224292702714e-05,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'Izz_pend',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component zz of the pendulum body about its CG '
                                '(own axes)',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'J_gen',
                 'unit': 'kg*m^2',
                 'description': 'rotor + gearhead inertia at the motor shaft',
                 'default': 9.500999999999999e-07,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'N_gear',
                 'unit': '-',
                 'description': 'gearhead reduction (motor turns per joint turn)',
                 'default': 43.56,
                 'lower': 1.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'R_load_phi_p',
                 'unit': 'ohm',
                 'description': 'load resistance of the phi_p generator (0 = shorted)',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'R_load_theta_p',
                 'unit': 'ohm',
                 'description': 'load resistance of the theta_p generator (0 = shorted)',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'R_t',
                 'unit': 'ohm',
                 'description': 'generator terminal resistance',
                 'default': 1.84,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'a33',
                 'unit': 'kg',
                 'description': 'added mass 33',
                 'default': 48.98,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'a35',
                 'unit': 'kg*m',
                 'description': 'added mass coupling 35',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'a44',
                 'unit': 'kg*m^2',
                 'description': 'added mass 44',
                 'default': 0.294186125,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'a53',
                 'unit': 'kg*m',
                 'description': 'added mass coupling 53',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'a55',
                 'unit': 'kg*m^2',
                 'description': 'added mass 55',
                 'default': 7.6421045,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'b33',
                 'unit': 'kg/s',
                 'description': 'radiation (+ viscous) damping 33',
                 'default': 299.46117737403387,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'b35',
                 'unit': 'kg*m/s',
                 'description': 'radiation (+ viscous) damping coupling 35',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'b44',
                 'unit': 'kg*m^2/s',
                 'description': 'radiation (+ viscous) damping 44',
                 'default': 1.7616631272811676,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'b53',
                 'unit': 'kg*m/s',
                 'description': 'radiation (+ viscous) damping coupling 53',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'b55',
                 'unit': 'kg*m^2/s',
                 'description': 'radiation (+ viscous) damping 55',
                 'default': 68.24925328769241,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'c33',
                 'unit': 'N/m',
                 'description': 'hydrostatic restoring 33 (buoyancy only about the CG)',
                 'default': 5721.531540567745,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'c35',
                 'unit': 'N',
                 'description': 'hydrostatic restoring coupling 35',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'c44',
                 'unit': 'N*m/rad',
                 'description': 'hydrostatic restoring 44 (buoyancy only about the CG)',
                 'default': 131.6553012,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'c53',
                 'unit': 'N',
                 'description': 'hydrostatic restoring coupling 53',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'c55',
                 'unit': 'N*m/rad',
                 'description': 'hydrostatic restoring 55 (buoyancy only about the CG)',
                 'default': 1904.7275256146688,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'c_pto_phi_p',
                 'unit': 'N*m*s/rad',
                 'description': 'linear PTO damping on the phi_p joint',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'c_pto_theta_p',
                 'unit': 'N*m*s/rad',
                 'description': 'linear PTO damping on the theta_p joint',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'c_visc_phi_p',
                 'unit': 'N*m*s/rad',
                 'description': 'viscous damping of the phi_p joint',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'c_visc_theta_p',
                 'unit': 'N*m*s/rad',
                 'description': 'viscous damping of the theta_p joint',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'eta_gear',
                 'unit': '-',
                 'description': 'gearhead efficiency',
                 'default': 0.81,
                 'lower': 0.0,
                 'upper': 1.0,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'friction_width',
                 'unit': 'rad/s',
                 'description': 'width of the smooth Coulomb sign tanh(qd/w); 0 = exact sign',
                 'default': 0.001,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'g',
                 'unit': 'm/s^2',
                 'description': 'gravitational acceleration',
                 'default': 9.81,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'k_n',
                 'unit': 'rpm/V',
                 'description': 'generator speed constant',
                 'default': 416.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'm_outer',
                 'unit': 'kg',
                 'description': 'mass of the outer gimbal body',
                 'default': 0.9965900000000001,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'm_pend',
                 'unit': 'kg',
                 'description': 'mass of the pendulum body',
                 'default': 1.23934,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'm_ship',
                 'unit': 'kg',
                 'description': 'mass of the complete ship (harvester included), = rho * '
                                'displaced volume',
                 'default': 48.98,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'n_gen_phi_p',
                 'unit': '-',
                 'description': 'number of generators driven by the phi_p joint (0 = none)',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'n_gen_theta_p',
                 'unit': '-',
                 'description': 'number of generators driven by the theta_p joint (0 = none)',
                 'default': 0.0,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'tau_c_phi_p',
                 'unit': 'N*m',
                 'description': 'Coulomb friction torque of the phi_p joint',
                 'default': 0.02561,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'tau_c_theta_p',
                 'unit': 'N*m',
                 'description': 'Coulomb friction torque of the theta_p joint',
                 'default': 0.01743,
                 'lower': 0.0,
                 'upper': None,
                 'lower_inclusive': True,
                 'upper_inclusive': True},
                {'name': 'x_pp',
                 'unit': 'm',
                 'description': "pendulum pivot x-position from the ship's CG (ship axes, "
                                'Table 6.1)',
                 'default': -0.141,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'y_pp',
                 'unit': 'm',
                 'description': "pendulum pivot y-position from the ship's CG (ship axes, "
                                'Table 6.1)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'z_outer',
                 'unit': 'm',
                 'description': 'CG z-offset of the outer gimbal body from the pivot (own '
                                'axes)',
                 'default': 0.0014055291544165431,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'z_pend',
                 'unit': 'm',
                 'description': 'CG z-offset of the pendulum body from the pivot (own axes)',
                 'default': -0.27801,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'z_pp',
                 'unit': 'm',
                 'description': "pendulum pivot z-position from the ship's CG (ship axes, "
                                'Table 6.1)',
                 'default': 0.414,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True}],
 'outputs': [{'name': 'tau_pto_theta_p',
              'unit': 'N*m',
              'description': 'PTO torque acting on the joint (theta_p)'},
             {'name': 'P_pto_theta_p',
              'unit': 'W',
              'description': 'mechanical power absorbed by the PTO (theta_p)'},
             {'name': 'P_elec_theta_p',
              'unit': 'W',
              'description': 'electrical power generated (copper loss + load) (theta_p)'},
             {'name': 'P_load_theta_p',
              'unit': 'W',
              'description': 'electrical power delivered to the load resistance (theta_p)'},
             {'name': 'P_friction_theta_p',
              'unit': 'W',
              'description': 'power dissipated by joint friction (theta_p)'},
             {'name': 'tau_pto_phi_p',
              'unit': 'N*m',
              'description': 'PTO torque acting on the joint (phi_p)'},
             {'name': 'P_pto_phi_p',
              'unit': 'W',
              'description': 'mechanical power absorbed by the PTO (phi_p)'},
             {'name': 'P_elec_phi_p',
              'unit': 'W',
              'description': 'electrical power generated (copper loss + load) (phi_p)'},
             {'name': 'P_load_phi_p',
              'unit': 'W',
              'description': 'electrical power delivered to the load resistance (phi_p)'},
             {'name': 'P_friction_phi_p',
              'unit': 'W',
              'description': 'power dissipated by joint friction (phi_p)'},
             {'name': 'P_pto',
              'unit': 'W',
              'description': 'mechanical power absorbed by the PTO (all joints)'},
             {'name': 'P_elec',
              'unit': 'W',
              'description': 'electrical power generated (copper loss + load) (all joints)'},
             {'name': 'P_load',
              'unit': 'W',
              'description': 'electrical power delivered to the load resistance (all joints)'},
             {'name': 'P_friction',
              'unit': 'W',
              'description': 'power dissipated by joint friction (all joints)'},
             {'name': 'cg_x', 'unit': 'm', 'description': 'pendulum CG position along world x'},
             {'name': 'cg_y', 'unit': 'm', 'description': 'pendulum CG position along world y'},
             {'name': 'cg_z', 'unit': 'm', 'description': 'pendulum CG position along world z'},
             {'name': 'cg_shift_x',
              'unit': 'm',
              'description': 'shift of the system CG along ship axis x from its position at '
                             'rest'},
             {'name': 'cg_shift_y',
              'unit': 'm',
              'description': 'shift of the system CG along ship axis y from its position at '
                             'rest'},
             {'name': 'cg_shift_z',
              'unit': 'm',
              'description': 'shift of the system CG along ship axis z from its position at '
                             'rest'},
             {'name': 'P_wave',
              'unit': 'W',
              'description': 'work rate of the wave excitation F3, F4, F5'},
             {'name': 'P_hull',
              'unit': 'W',
              'description': 'power absorbed by radiation and viscous hull damping (and any '
                             'non-symmetric A, C part)'},
             {'name': 'P_base',
              'unit': 'W',
              'description': "net power from the water: P_wave - P_hull (the 'base' of the "
                             'energy audit)'}],
 'constraints': [{'description': 'heave mass m_ship + a33 >= 0',
                  'parameters': ['a33', 'm_ship']},
                 {'description': 'roll inertia I44 + a44 >= 0', 'parameters': ['I44', 'a44']},
                 {'description': 'heave-pitch mass block positive definite: (m+a33)(I55+a55) - '
                                 '((a35+a53)/2)^2 >= 0',
                  'parameters': ['I55', 'a33', 'a35', 'a53', 'a55', 'm_ship']},
                 {'description': 'ship inertia triangle inequality I44 + I55 >= I66',
                  'parameters': ['I44', 'I55', 'I66']},
                 {'description': 'ship inertia triangle inequality I55 + I66 >= I44',
                  'parameters': ['I44', 'I55', 'I66']},
                 {'description': 'ship inertia triangle inequality I44 + I66 >= I55',
                  'parameters': ['I44', 'I55', 'I66']},
                 {'description': 'hull mass m_ship - m_pend - m_outer > 0 (the harvester is '
                                 "part of the complete ship's mass)",
                  'parameters': ['m_outer', 'm_pend', 'm_ship']},
                 {'description': 'hull second moment along x about its CG >= 0 (I44, I55, I66 '
                                 "must exceed the harvester's share)",
                  'parameters': ['I44',
                                 'I55',
                                 'I66',
                                 'Ixx_outer',
                                 'Ixx_pend',
                                 'Iyy_outer',
                                 'Iyy_pend',
                                 'Izz_outer',
                                 'Izz_pend',
                                 'm_outer',
                                 'm_pend',
                                 'm_ship',
                                 'x_pp']},
                 {'description': 'hull second moment along y about its CG >= 0 (I44, I55, I66 '
                                 "must exceed the harvester's share)",
                  'parameters': ['I44',
                                 'I55',
                                 'I66',
                                 'Ixx_outer',
                                 'Ixx_pend',
                                 'Iyy_outer',
                                 'Iyy_pend',
                                 'Izz_outer',
                                 'Izz_pend',
                                 'm_outer',
                                 'm_pend',
                                 'm_ship',
                                 'y_pp']},
                 {'description': 'hull second moment along z about its CG >= 0 (I44, I55, I66 '
                                 "must exceed the harvester's share)",
                  'parameters': ['I44',
                                 'I55',
                                 'I66',
                                 'Ixx_outer',
                                 'Ixx_pend',
                                 'Iyy_outer',
                                 'Iyy_pend',
                                 'Izz_outer',
                                 'Izz_pend',
                                 'm_outer',
                                 'm_pend',
                                 'm_ship',
                                 'z_outer',
                                 'z_pend',
                                 'z_pp']},
                 {'description': 'pendulum: principal second moment S[0,0] >= 0 (triangle '
                                 'inequality of the inertia tensor)',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: principal second moment S[1,1] >= 0 (triangle '
                                 'inequality of the inertia tensor)',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: principal second moment S[2,2] >= 0 (triangle '
                                 'inequality of the inertia tensor)',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: 2x2 minor (0,1) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: 2x2 minor (1,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: 2x2 minor (0,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: det of the second-moment tensor >= 0',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'outer body: principal second moment S[0,0] >= 0 (triangle '
                                 'inequality of the inertia tensor)',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: principal second moment S[1,1] >= 0 (triangle '
                                 'inequality of the inertia tensor)',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: principal second moment S[2,2] >= 0 (triangle '
                                 'inequality of the inertia tensor)',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: 2x2 minor (0,1) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: 2x2 minor (1,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: 2x2 minor (0,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: det of the second-moment tensor >= 0',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Izz_outer']}],
 'singularities': [],
 'single_lagrangian': True,
 'references': "beyond the thesis (Chapter 6's coupled system from one Lagrangian; ship eqs "
               '6.1-6.3, pendulum as full_gimbal)',
 'notes': ['m_ship, I44, I55, I66 and c33..c55 describe the complete ship with the harvester '
           'locked at rest; the hull is that ship minus the frozen bodies.',
           'Joint angles theta_p, phi_p are relative to the ship; joint losses and PTOs act on '
           'the relative rates.']}


def build(q, qd, qdd, u, p):
    """Expressions of the model in terms of the symbols q, qd, qdd, u, p."""
    z_s = q[0]
    phi_s = q[1]
    theta_s = q[2]
    theta_p = q[3]
    phi_p = q[4]
    z_s_dot = qd[0]
    phi_s_dot = qd[1]
    theta_s_dot = qd[2]
    theta_p_dot = qd[3]
    phi_p_dot = qd[4]
    z_s_ddot = qdd[0]
    phi_s_ddot = qdd[1]
    theta_s_ddot = qdd[2]
    theta_p_ddot = qdd[3]
    phi_p_ddot = qdd[4]
    F3 = u[0]
    F4 = u[1]
    F5 = u[2]
    I44 = p[0]
    I55 = p[1]
    I66 = p[2]
    Ixx_outer = p[3]
    Ixx_pend = p[4]
    Iyy_outer = p[5]
    Iyy_pend = p[6]
    Izz_outer = p[7]
    Izz_pend = p[8]
    J_gen = p[9]
    N_gear = p[10]
    R_load_phi_p = p[11]
    R_load_theta_p = p[12]
    R_t = p[13]
    a33 = p[14]
    a35 = p[15]
    a44 = p[16]
    a53 = p[17]
    a55 = p[18]
    b33 = p[19]
    b35 = p[20]
    b44 = p[21]
    b53 = p[22]
    b55 = p[23]
    c33 = p[24]
    c35 = p[25]
    c44 = p[26]
    c53 = p[27]
    c55 = p[28]
    c_pto_phi_p = p[29]
    c_pto_theta_p = p[30]
    c_visc_phi_p = p[31]
    c_visc_theta_p = p[32]
    eta_gear = p[33]
    friction_width = p[34]
    g = p[35]
    k_n = p[36]
    m_outer = p[37]
    m_pend = p[38]
    m_ship = p[39]
    n_gen_phi_p = p[40]
    n_gen_theta_p = p[41]
    tau_c_phi_p = p[42]
    tau_c_theta_p = p[43]
    x_pp = p[44]
    y_pp = p[45]
    z_outer = p[46]
    z_pend = p[47]
    z_pp = p[48]
    _x0 = a33 + m_ship
    _x1 = cos(phi_s)
    _x2 = sin(phi_p)
    _x3 = m_outer*z_outer
    _x4 = _x2*_x3
    _x5 = _x1*_x4
    _x6 = sin(phi_s)
    _x7 = cos(theta_s)
    _x8 = cos(phi_p)
    _x9 = _x6*_x7
    _x10 = _x3*_x9
    _x11 = _x10*_x8
    _x12 = m_pend*z_pend
    _x13 = cos(theta_p)
    _x14 = _x13*_x2
    _x15 = _x1*_x14
    _x16 = _x12*_x15
    _x17 = sin(theta_s)
    _x18 = sin(theta_p)
    _x19 = _x18*_x6
    _x20 = _x17*_x19
    _x21 = _x12*_x20
    _x22 = _x12*_x9
    _x23 = _x13*_x8
    _x24 = _x22*_x23
    _x25 = -_x11 - _x16 - _x21 - _x24 - _x5 + _x6*_x7*m_outer*z_outer + _x6*_x7*m_pend*z_pend
    _x26 = _x1*_x17
    _x27 = _x26*_x3
    _x28 = _x12*_x26
    _x29 = _x18*_x7
    _x30 = _x12*_x29
    _x31 = _x1*_x30
    _x32 = _x27*_x8
    _x33 = _x13*_x17
    _x34 = _x1*_x33
    _x35 = _x12*_x34
    _x36 = _x35*_x8
    _x37 = _x27 + _x28 + _x31 - _x32 - _x36
    _x38 = _x19*_x2
    _x39 = _x1*_x8
    _x40 = _x29*_x39
    _x41 = _x12*(_x34 + _x38 - _x40)
    _x42 = _x6*_x8
    _x43 = _x3*_x42
    _x44 = _x5*_x7
    _x45 = _x12*_x13
    _x46 = _x42*_x45
    _x47 = _x16*_x7
    _x48 = -_x43 - _x44 - _x46 - _x47
    _x49 = _x7**2
    _x50 = I44*_x49
    _x51 = _x17**2
    _x52 = I66*_x51
    _x53 = Ixx_pend*_x49
    _x54 = Izz_outer*_x51
    _x55 = Izz_pend*_x51
    _x56 = _x4*y_pp
    _x57 = 2*z_pp
    _x58 = _x3*_x57
    _x59 = _x49*_x58
    _x60 = _x12*_x57
    _x61 = _x49*_x60
    _x62 = 2*_x3
    _x63 = _x7*x_pp
    _x64 = _x17*_x63
    _x65 = 2*_x64
    _x66 = _x12*y_pp
    _x67 = _x14*_x66
    _x68 = _x13**2
    _x69 = _x53*_x68
    _x70 = _x2**2
    _x71 = _x51*_x70
    _x72 = _x8**2
    _x73 = _x54*_x72
    _x74 = _x18**2
    _x75 = Izz_pend*_x74
    _x76 = _x49*_x75
    _x77 = z_pend**2
    _x78 = _x77*m_pend
    _x79 = _x49*_x78
    _x80 = _x12*x_pp
    _x81 = 2*_x18
    _x82 = _x80*_x81
    _x83 = _x3*_x8
    _x84 = _x17*z_pp
    _x85 = 2*_x84
    _x86 = z_outer**2
    _x87 = _x86*m_outer
    _x88 = _x71*_x87
    _x89 = _x71*_x78
    _x90 = _x68*_x79
    _x91 = _x33*_x8
    _x92 = 2*_x91
    _x93 = Ixx_pend*_x29
    _x94 = Izz_pend*_x29
    _x95 = _x12*_x63
    _x96 = Ixx_pend*_x74
    _x97 = _x72*_x96
    _x98 = _x55*_x72
    _x99 = _x68*_x98
    _x100 = _x78*_x8
    _x101 = _x100*_x29
    _x102 = _x101*_x33
    _x103 = _x72*_x78
    _x104 = _x51*_x74
    _x105 = _x103*_x104
    _x106 = _x17*y_pp
    _x107 = _x106*_x3
    _x108 = _x106*_x12
    _x109 = _x17*_x2
    _x110 = _x109*_x8
    _x111 = Iyy_outer*_x110
    _x112 = Iyy_pend*_x8
    _x113 = _x109*_x112
    _x114 = _x4*_x63
    _x115 = _x4*_x84
    _x116 = _x30*y_pp
    _x117 = Izz_outer*_x110
    _x118 = _x107*_x8
    _x119 = _x14*_x29
    _x120 = Izz_pend*_x119
    _x121 = _x12*_x14
    _x122 = _x121*_x63
    _x123 = _x121*_x84
    _x124 = Ixx_pend*_x119
    _x125 = _x110*_x87
    _x126 = _x100*_x109
    _x127 = _x66*_x91
    _x128 = _x110*_x96
    _x129 = Izz_pend*_x68
    _x130 = _x110*_x129
    _x131 = _x119*_x78
    _x132 = _x126*_x74
    _x133 = _x107 + _x108 + _x111 + _x113 + _x114 + _x115 + _x116 - _x117 - _x118 + _x120 + _x122 + _x123 - _x124 + _x125 + _x126 - _x127 - _x128 - _x130 - _x131 - _x132
    _x134 = Iyy_pend*_x109
    _x135 = _x109*_x78
    _x136 = _x116*_x8
    _x137 = _x2*_x30*z_pp
    _x138 = _x13*_x17*m_pend*y_pp*z_pend - _x134 - _x135 - _x136 - _x137 + _x17*_x18*_x2*m_pend*x_pp*z_pend
    _x139 = Ixx_outer*_x7
    _x140 = _x7*_x87
    _x141 = Ixx_pend*_x68
    _x142 = _x141*_x7
    _x143 = _x7*_x75
    _x144 = _x7*z_pp
    _x145 = _x144*_x83
    _x146 = _x3*x_pp
    _x147 = _x146*_x8
    _x148 = _x147*_x17
    _x149 = _x56*_x7
    _x150 = _x18*_x91
    _x151 = Ixx_pend*_x150
    _x152 = _x45*_x8
    _x153 = _x144*_x152
    _x154 = _x68*_x78
    _x155 = _x154*_x7
    _x156 = Izz_pend*_x150
    _x157 = _x80*_x91
    _x158 = _x67*_x7
    _x159 = _x18*_x33
    _x160 = _x100*_x159
    _x161 = _x139 + _x140 + _x142 + _x143 + _x145 - _x148 - _x149 + _x151 + _x153 + _x155 - _x156 - _x157 - _x158 + _x160
    _x162 = Iyy_outer*_x72
    _x163 = Iyy_pend*_x72
    _x164 = Izz_outer*_x70
    _x165 = _x70*_x96
    _x166 = _x129*_x70
    _x167 = _x72*_x87
    _x168 = _x70*_x74
    _x169 = _x168*_x78
    _x170 = I55 + a55
    _x171 = _x45*z_pp
    _x172 = -_x100 - _x112 - _x171 + _x18*_x8*m_pend*x_pp*z_pend
    _x173 = _x13*_x18
    _x174 = Izz_pend*_x173
    _x175 = _x45*x_pp
    _x176 = Ixx_pend*_x173
    _x177 = _x173*_x78
    _x178 = _x2*(_x146 + _x174 + _x175 - _x176 - _x177)
    _x179 = N_gear**2
    _x180 = J_gen*_x179
    _x181 = _x180*n_gen_theta_p
    _x182 = _x180*n_gen_phi_p
    _x183 = b35*theta_s_dot
    _x184 = c35*theta_s
    _x185 = phi_p_dot**2
    _x186 = _x4*_x6
    _x187 = phi_s_dot**2
    _x188 = _x187*_x7
    _x189 = _x1*_x3
    _x190 = theta_s_dot**2
    _x191 = _x190*_x7
    _x192 = _x1*_x12
    _x193 = _x14*_x6
    _x194 = _x12*_x193
    _x195 = theta_p_dot**2
    _x196 = phi_p_dot*phi_s_dot
    _x197 = 2*_x196
    _x198 = _x197*_x2
    _x199 = phi_p_dot*theta_s_dot
    _x200 = _x109*_x199
    _x201 = phi_s_dot*theta_s_dot
    _x202 = _x17*_x201
    _x203 = 2*_x202
    _x204 = phi_p_dot*theta_p_dot
    _x205 = 2*_x204
    _x206 = _x12*_x8
    _x207 = phi_s_dot*theta_p_dot
    _x208 = _x2*_x207
    _x209 = _x208*_x81
    _x210 = theta_p_dot*theta_s_dot
    _x211 = 2*_x7
    _x212 = _x210*_x211*_x45
    _x213 = _x2*_x204
    _x214 = 2*_x213
    _x215 = _x199*_x2
    _x216 = 2*_x215
    _x217 = 2*_x207
    _x218 = _x18*_x26
    _x219 = _x12*_x218
    _x220 = 2*_x8
    _x221 = Ixx_outer*_x17
    _x222 = _x112*_x17
    _x223 = Iyy_pend*_x2
    _x224 = _x210*_x223
    _x225 = _x203*_x7
    _x226 = _x22*g
    _x227 = _x17*_x199
    _x228 = _x83*y_pp
    _x229 = _x227*_x70
    _x230 = Izz_outer*_x72
    _x231 = _x191*y_pp
    _x232 = _x190*_x2
    _x233 = _x232*_x8
    _x234 = Izz_outer*_x233
    _x235 = _x13*_x205
    _x236 = _x185*_x7
    _x237 = _x144*_x4
    _x238 = 2*_x201
    _x239 = _x238*_x51
    _x240 = 2*_x49
    _x241 = _x201*_x240
    _x242 = _x109*_x146
    _x243 = _x17*_x204
    _x244 = _x100*_x243
    _x245 = _x2*_x210
    _x246 = _x245*_x78
    _x247 = _x246*_x7
    _x248 = _x18*_x195
    _x249 = 4*_x201*_x7*_x84
    _x250 = _x152*y_pp
    _x251 = Iyy_outer*_x233
    _x252 = _x112*_x232
    _x253 = _x8*_x96
    _x254 = _x243*_x8
    _x255 = Ixx_pend*_x159
    _x256 = _x185*_x2
    _x257 = _x173*_x53
    _x258 = _x245*_x96
    _x259 = Iyy_outer*_x8
    _x260 = _x198*_x51
    _x261 = Iyy_outer*_x202*_x70
    _x262 = Iyy_pend*_x202*_x70
    _x263 = _x198*_x8
    _x264 = _x202*_x230
    _x265 = _x174*_x240
    _x266 = _x129*_x245
    _x267 = Izz_pend*_x159
    _x268 = _x121*_x144
    _x269 = _x217*_x51
    _x270 = _x18*_x201
    _x271 = _x33*_x80
    _x272 = _x17*x_pp
    _x273 = _x206*_x81
    _x274 = _x33*_x66
    _x275 = _x129*_x72
    _x276 = _x103*_x227
    _x277 = _x29*_x78
    _x278 = _x233*_x96
    _x279 = _x129*_x233
    _x280 = _x100*_x232
    _x281 = _x280*_x7
    _x282 = _x17*_x7
    _x283 = _x217*_x282
    _x284 = _x17*_x207
    _x285 = _x284*_x8
    _x286 = 2*_x285
    _x287 = _x238*_x8
    _x288 = _x129*_x8
    _x289 = _x173*_x287
    _x290 = _x198*_x33
    _x291 = 2*_x245
    _x292 = _x18*_x8
    _x293 = _x175*_x8
    _x294 = _x8*_x87
    _x295 = _x159*_x78
    _x296 = _x173*_x217
    _x297 = _x70*_x78
    _x298 = _x55*_x68
    _x299 = _x100*_x173
    _x300 = _x100*_x33
    _x301 = _x100*_x104
    _x302 = b53*z_s_dot
    _x303 = c53*z_s
    _x304 = _x221*phi_s_dot
    _x305 = _x17*_x188
    _x306 = _x17*_x196
    _x307 = _x213*_x78
    _x308 = _x12*z_pp
    _x309 = _x187*_x51
    _x310 = _x208*_x7
    _x311 = _x310*_x78
    _x312 = _x63*_x83
    _x313 = _x83*_x85
    _x314 = _x17*_x187
    _x315 = 2*_x210*_x70
    _x316 = _x187*_x49
    _x317 = _x152*_x63
    _x318 = _x152*_x85
    _x319 = _x188*_x85
    _x320 = _x314*_x63
    _x321 = _x12*_x320
    _x322 = _x173*_x187
    _x323 = _x190*_x70
    _x324 = _x2*_x201
    _x325 = _x190*z_pp
    _x326 = _x12*_x325
    _x327 = _x13*_x197
    _x328 = _x308*_x316
    _x329 = 900*_x179/(pi**2*k_n**2)
    _x330 = _x329/eta_gear
    _x331 = n_gen_theta_p/(R_load_theta_p + R_t)
    _x332 = _x330*_x331
    _x333 = _x324*_x81
    _x334 = c_visc_theta_p*theta_p_dot + tau_c_theta_p*smooth_sign(theta_p_dot, friction_width)
    _x335 = c_visc_phi_p*phi_p_dot
    _x336 = tau_c_phi_p*smooth_sign(phi_p_dot, friction_width)
    _x337 = _x202*_x87
    _x338 = _x13*_x217
    _x339 = _x100*_x284
    _x340 = _x7*g
    _x341 = _x2*_x309
    _x342 = _x103*_x202
    _x343 = _x23*_x238
    _x344 = _x187*_x63
    _x345 = _x187*_x2
    _x346 = _x345*_x8
    _x347 = _x316*z_pp
    _x348 = _x33*_x345
    _x349 = n_gen_phi_p/(R_load_phi_p + R_t)
    _x350 = _x330*_x349
    _x351 = (1/2)*a35
    _x352 = theta_s_dot*z_s_dot
    _x353 = (1/2)*a53
    _x354 = (1/2)*_x190
    _x355 = (1/2)*Ixx_outer
    _x356 = (1/2)*Iyy_outer
    _x357 = (1/2)*Iyy_pend
    _x358 = z_s_dot**2
    _x359 = (1/2)*_x358
    _x360 = (1/2)*_x187
    _x361 = _x3*_x325
    _x362 = (1/2)*_x185
    _x363 = (1/2)*_x195
    _x364 = phi_s_dot*z_s_dot
    _x365 = _x18*_x80
    _x366 = phi_p_dot*z_s_dot
    _x367 = _x171*_x8
    _x368 = theta_p_dot*z_s_dot
    _x369 = _x12*_x368
    _x370 = (1/2)*Ixx_pend
    _x371 = _x187*_x71
    _x372 = (1/2)*Izz_pend
    _x373 = _x187*_x91
    _x374 = (1/2)*_x184
    _x375 = (1/2)*_x303
    _x376 = _x39*_x7
    _x377 = _x332 + c_pto_theta_p
    _x378 = _x195*_x377
    _x379 = _x195*_x329
    _x380 = _x331*_x379
    _x381 = R_t**2
    _x382 = 2*R_t
    _x383 = R_load_theta_p*_x379*n_gen_theta_p/(R_load_theta_p**2 + R_load_theta_p*_x382 + _x381)
    _x384 = _x334*theta_p_dot
    _x385 = _x350 + c_pto_phi_p
    _x386 = _x185*_x385
    _x387 = _x185*_x329
    _x388 = _x349*_x387
    _x389 = R_load_phi_p*_x387*n_gen_phi_p/(R_load_phi_p**2 + R_load_phi_p*_x382 + _x381)
    _x390 = phi_p_dot*(_x335 + _x336)
    _x391 = 1/m_ship
    _x392 = _x3*_x391
    _x393 = _x12*_x391
    _x394 = _x393*_x49
    _x395 = _x6**2
    _x396 = _x1**2
    _x397 = _x391*_x51
    _x398 = _x12*_x397
    _x399 = _x18*_x398
    _x400 = _x391*_x83
    _x401 = _x282*_x400
    _x402 = _x393*_x7*_x91
    _x403 = _x391*_x4
    _x404 = _x14*_x393
    _x405 = _x3*_x397
    _x406 = _x17*_x30*_x391
    _x407 = _x392*_x49
    _x408 = _x400*_x49
    _x409 = _x152*_x391*_x49
    _x410 = theta_s_ddot*z_s_dot
    _x411 = theta_s_dot*z_s_ddot
    _x412 = _x183*z_s_dot + _x187*b44 + _x190*b55 + _x302*theta_s_dot + _x351*_x410 - _x351*_x411 - _x353*_x410 + _x353*_x411 + _x358*b33 + _x374*z_s_dot + _x375*theta_s_dot - 1/2*c35*theta_s_dot*z_s - 1/2*c53*theta_s*z_s_dot
    _x413 = (1/2)*I44
    _x414 = _x413*m_ship
    _x415 = _x355*m_outer
    _x416 = _x355*m_pend
    _x417 = _x370*m_outer
    _x418 = _x370*m_pend
    _x419 = _x413*m_outer
    _x420 = _x413*m_pend
    _x421 = _x355*m_ship
    _x422 = _x370*m_ship
    _x423 = m_ship*x_pp**2
    _x424 = (1/2)*I66
    _x425 = _x424*m_outer
    _x426 = _x424*m_pend
    _x427 = (1/2)*Izz_outer
    _x428 = _x427*m_ship
    _x429 = _x372*m_ship
    _x430 = (1/2)*m_ship
    _x431 = I66*_x430
    _x432 = _x427*m_outer
    _x433 = _x427*m_pend
    _x434 = _x372*m_outer
    _x435 = _x372*m_pend
    _x436 = _x425 + _x426 + _x428 + _x429 - _x431 - _x432 - _x433 - _x434 - _x435
    _x437 = (1/2)*I55
    _x438 = _x437*m_outer
    _x439 = _x437*m_pend
    _x440 = _x356*m_ship
    _x441 = _x357*m_ship
    _x442 = I55*_x430
    _x443 = _x356*m_outer
    _x444 = _x356*m_pend
    _x445 = _x357*m_outer
    _x446 = _x357*m_pend
    _x447 = _x438 + _x439 + _x440 + _x441 - _x442 - _x443 - _x444 - _x445 - _x446
    _x448 = m_ship*y_pp**2
    _x449 = -_x414 - _x415 - _x416 - _x417 - _x418 + _x419 + _x420 + _x421 + _x422
    _x450 = m_ship*z_pp**2
    _x451 = _x357 - _x370 + _x372
    _x452 = -_x357 + _x370 + _x372
    _x453 = _x357 + _x370 - _x372
    _x454 = Iyy_pend**2
    _x455 = (1/8)*Ixx_pend
    _x456 = Izz_pend**2
    _x457 = Ixx_pend**2
    _x458 = (1/8)*Iyy_pend
    _x459 = (1/8)*Izz_pend
    _x460 = -_x355 + _x356 + _x427
    _x461 = _x355 - _x356 + _x427
    _x462 = _x355 + _x356 - _x427
    _x463 = Iyy_outer**2
    _x464 = (1/8)*Ixx_outer
    _x465 = Izz_outer**2
    _x466 = Ixx_outer**2
    _x467 = (1/8)*Iyy_outer
    _x468 = (1/8)*Izz_outer
    return {
        "mass_matrix": [
            [_x0, _x25, _x37 + a35, _x41, _x48],
            [_x25, Iyy_outer*_x71 + Iyy_pend*_x71 + 2*_x102 + _x105 + _x12*_x65 + _x23*_x61 + _x30*_x85 + _x50 - _x51*_x82 + _x51*_x97 + _x52 - _x53 - _x54 - _x55 - 2*_x56 + _x59*_x8 - _x59 - _x61 + _x62*_x64 - _x65*_x83 - 2*_x67 + _x69 + _x73 + _x76 - _x79 + _x88 + _x89 + _x90 + _x92*_x93 - _x92*_x94 - _x92*_x95 + _x99 + a44, _x133, _x138, _x161],
            [_x37 + a53, _x133, -Iyy_outer - Iyy_pend + _x103 + _x162 + _x163 + _x164 + _x165 + _x166 + _x167 + _x169 + _x170 + _x23*_x60 + _x58*_x8 - _x58 - _x60 - _x78 - _x82 - _x87, _x172, _x178],
            [_x41, _x138, _x172, Iyy_pend + _x181 + _x78, 0],
            [_x48, _x161, _x178, 0, Ixx_outer + _x141 + _x154 + _x182 + _x75 + _x87],
        ],
        "forcing":
        [
            F3 + _x1*_x13*_x185*_x7*_x8*m_pend*z_pend + _x1*_x13*_x187*_x7*_x8*m_pend*z_pend + _x1*_x13*_x190*_x7*_x8*m_pend*z_pend + _x1*_x13*_x195*_x7*_x8*m_pend*z_pend + 2*_x1*_x13*_x8*m_pend*phi_p_dot*phi_s_dot*z_pend + _x1*_x17*_x18*_x187*m_pend*z_pend + _x1*_x17*_x18*_x190*m_pend*z_pend + _x1*_x17*_x18*_x195*m_pend*z_pend + _x1*_x185*_x7*_x8*m_outer*z_outer + _x1*_x187*_x7*_x8*m_outer*z_outer + _x1*_x190*_x7*_x8*m_outer*z_outer - _x1*_x212 + 2*_x1*_x8*m_outer*phi_p_dot*phi_s_dot*z_outer - _x10*_x198 - _x12*_x201*_x6*_x92 + 2*_x13*_x17*_x6*m_pend*phi_s_dot*theta_p_dot*z_pend + 2*_x17*_x6*m_outer*phi_s_dot*theta_s_dot*z_outer + 2*_x17*_x6*m_pend*phi_s_dot*theta_s_dot*z_pend + 2*_x18*_x6*_x7*m_pend*phi_s_dot*theta_s_dot*z_pend - _x183 - _x184 - _x185*_x186 - _x185*_x194 - _x186*_x187 - _x187*_x194 - _x188*_x189 - _x188*_x192 - _x189*_x191 - 2*_x189*_x200 - _x19*_x205*_x206 - _x191*_x192 - _x192*_x209 - _x194*_x195 - _x194*_x197*_x7 - _x203*_x43 - _x210*_x219*_x220 - _x214*_x31 - _x216*_x35 - _x217*_x30*_x42 - b33*z_s_dot - c33*z_s,  # z_s
            F4 + I44*_x225 - I66*_x225 - Ixx_pend*_x225 + Iyy_outer*_x229 + Iyy_pend*_x229 + Izz_outer*_x225 + Izz_pend*_x225 - _x10*g - _x100*_x260 - _x100*_x283*_x68 + _x100*_x283*_x74 - _x103*_x173*_x269 - _x103*_x225*_x74 + _x108*_x18*_x190 - _x108*_x210*_x8*_x81 + _x108*_x248 - _x109*_x196*_x62*_x63 + _x11*g - _x112*_x260 - _x116*_x214 - _x12*_x249 + _x129*_x254 + _x14*_x196*_x61 - _x140*_x203*_x70 - _x140*_x233 + _x141*_x227 - _x141*_x254 + _x142*_x203 + _x142*_x245 - _x142*_x286 + _x143*_x203 + _x143*_x245 - _x143*_x286 + _x146*_x239 - _x146*_x241 - _x147*_x239 + _x147*_x241 + _x151*_x291 + _x152*_x231 + _x152*_x249 + _x154*_x227 + _x155*_x203 + _x155*_x245 - _x156*_x291 + _x16*g - _x162*_x227 - _x163*_x227 - _x164*_x227 - _x165*_x227 - _x166*_x227 - _x167*_x227 - _x169*_x227 + _x175*_x269 + _x176*_x239*_x8 - _x176*_x269*_x72 + 4*_x18*_x202*_x95 + _x185*_x237 - _x185*_x242 + _x185*_x268 - _x190*_x237 + _x190*_x242 - _x190*_x268 - _x191*_x66 - _x195*_x2*_x271 + _x195*_x250*_x7 + _x195*_x268 + _x196*_x4*_x49*_x57 + _x197*_x228 + _x197*_x250 + _x198*_x301 + _x199*_x221 - _x200*_x62*y_pp + _x201*_x265*_x8 + _x204*_x222 - _x204*_x272*_x273 + _x204*_x29*_x60*_x8 - _x207*_x265 - _x207*_x273*_x64 + _x207*_x292*_x61 - _x207*_x45*_x7*_x85 - _x209*_x66 + _x21*g - _x211*_x261 - _x211*_x262 - _x211*_x264 - _x212*y_pp - _x216*_x274 + _x217*_x257 + _x224*_x7 - _x225*_x275 - _x225*_x297 - _x225*_x78 - _x225*_x97 + _x226*_x23 - _x226 + _x227*_x230 + _x227*_x275 + _x227*_x75 + _x227*_x87 + _x227*_x97 + _x228*_x236 + _x229*_x78 + _x229*_x87 - _x231*_x3 + _x231*_x83 - _x232*_x255 + _x232*_x267 + _x232*_x271 - _x232*_x295 + _x234*_x7 + _x235*_x277 + _x235*_x93 - _x235*_x94 + _x236*_x250 - _x239*_x293 + _x239*_x299 + _x239*_x80 + _x241*_x293 - _x241*_x80 + _x243*_x253 - _x244*_x68 + _x244*_x74 + _x244 + _x245*_x300*_x81 - _x247*_x74 + _x247 - _x249*_x3 + _x249*_x83 - _x251*_x7 - _x252*_x7 + _x253*_x260 + _x253*_x283 - _x254*_x75 + _x255*_x256 - _x256*_x267 - _x256*_x271 + _x256*_x295 - _x257*_x287 - _x258*_x7 - _x259*_x260 - _x260*_x294 + _x263*_x298 + _x263*_x54 - _x266*_x7 + _x270*_x51*_x60 - _x270*_x61 + _x276*_x74 - _x276 + _x277*_x290 + _x278*_x7 + _x279*_x7 + _x281*_x74 - _x281 + _x283*_x288 - _x289*_x55 - _x289*_x79 + _x290*_x93 - _x290*_x94 - _x290*_x95 + _x296*_x79 + _x296*_x98 + _x5*g - b44*phi_s_dot - c44*phi_s,  # phi_s
            F5 - I44*_x305 + I66*_x17*_x187*_x7 + 2*Ixx_pend*_x13*_x17*_x18*_x2*_x8*phi_s_dot*theta_p_dot + Ixx_pend*_x13*_x18*_x185*_x8 + Ixx_pend*_x13*_x18*_x187*_x49*_x8 + 2*Ixx_pend*_x13*_x18*_x7*_x8*phi_p_dot*phi_s_dot + Ixx_pend*_x17*_x187*_x7*_x72*_x74 + Ixx_pend*_x17*_x187*_x7 + Ixx_pend*_x17*_x72*_x74*phi_p_dot*phi_s_dot + Ixx_pend*_x2*_x68*_x7*phi_s_dot*theta_p_dot + Ixx_pend*_x2*_x68*phi_p_dot*theta_p_dot + Iyy_outer*_x17*_x187*_x7*_x70 + Iyy_outer*_x17*_x70*phi_p_dot*phi_s_dot + 2*Iyy_outer*_x2*_x8*phi_p_dot*theta_s_dot + Iyy_pend*_x17*_x187*_x7*_x70 + Iyy_pend*_x17*_x70*phi_p_dot*phi_s_dot + 2*Iyy_pend*_x2*_x8*phi_p_dot*theta_s_dot + Izz_outer*_x17*_x187*_x7*_x72 + Izz_outer*_x17*_x72*phi_p_dot*phi_s_dot - Izz_outer*_x216*_x8 - Izz_outer*_x305 + Izz_pend*_x13*_x18*_x187*_x51*_x8 + 2*Izz_pend*_x13*_x18*_x70*theta_p_dot*theta_s_dot + Izz_pend*_x17*_x187*_x68*_x7*_x72 + Izz_pend*_x17*_x68*_x72*phi_p_dot*phi_s_dot + Izz_pend*_x2*_x7*_x74*phi_s_dot*theta_p_dot + Izz_pend*_x2*_x74*phi_p_dot*theta_p_dot - Izz_pend*_x305 + _x1*_x13*_x17*_x8*g*m_pend*z_pend + _x1*_x17*_x8*g*m_outer*z_outer - _x100*_x216*_x74 - _x103*_x306 - _x129*_x213 - _x129*_x215*_x220 - _x129*_x310 + 2*_x13*_x17*_x18*_x2*_x77*_x8*m_pend*phi_s_dot*theta_p_dot + _x13*_x18*_x185*_x77*_x8*m_pend + _x13*_x18*_x187*_x49*_x77*_x8*m_pend + 2*_x13*_x18*_x7*_x77*_x8*m_pend*phi_p_dot*phi_s_dot + _x13*_x187*_x51*_x8*m_pend*x_pp*z_pend + 2*_x13*_x2*m_pend*phi_p_dot*theta_s_dot*z_pend*z_pp + 2*_x13*m_pend*theta_p_dot*theta_s_dot*x_pp*z_pend - _x141*_x306 - _x142*_x314 - _x143*_x314 - _x146*_x309 - _x147*_x185 - _x147*_x316 - _x152*_x319 - _x154*_x306 - _x155*_x314 - 2*_x156*_x208 - _x162*_x306 - _x163*_x306 - _x164*_x306 - _x165*_x306 - _x166*_x306 - _x167*_x306 - _x169*_x306 + 2*_x17*_x18*_x2*m_pend*phi_s_dot*theta_p_dot*z_pend*z_pp + _x17*_x187*_x7*_x70*_x77*m_pend + _x17*_x187*_x7*_x70*_x86*m_outer + _x17*_x187*_x7*_x72*_x74*_x77*m_pend + _x17*_x187*_x7*_x77*m_pend + 2*_x17*_x187*_x7*m_outer*z_outer*z_pp + 2*_x17*_x187*_x7*m_pend*z_pend*z_pp + _x17*_x70*_x77*m_pend*phi_p_dot*phi_s_dot + _x17*_x70*_x86*m_outer*phi_p_dot*phi_s_dot + _x17*_x72*_x74*_x77*m_pend*phi_p_dot*phi_s_dot - _x174*_x185*_x8 - _x174*_x316*_x8 - _x176*_x309*_x8 - _x176*_x315 - _x177*_x315 + _x18*_x187*_x49*m_pend*z_pend*z_pp + 2*_x18*_x2*_x7*m_pend*phi_s_dot*theta_p_dot*x_pp*z_pend + 2*_x18*_x2*m_pend*phi_p_dot*theta_p_dot*x_pp*z_pend - _x18*_x308*_x309 + 2*_x18*_x8*m_pend*theta_p_dot*theta_s_dot*z_pend*z_pp - _x185*_x293 + _x187*_x49*m_outer*x_pp*z_outer + _x187*_x49*m_pend*x_pp*z_pend + _x187*_x51*_x8*m_outer*x_pp*z_outer - _x195*_x293 - _x196*_x313 - _x196*_x318 - _x197*_x23*_x94 - _x197*_x312 - _x197*_x317 + _x2*_x68*_x7*_x77*m_pend*phi_s_dot*theta_p_dot + _x2*_x68*_x77*m_pend*phi_p_dot*theta_p_dot + 2*_x2*_x77*_x8*m_pend*phi_p_dot*theta_s_dot + 2*_x2*_x8*_x86*m_outer*phi_p_dot*theta_s_dot + 2*_x2*m_outer*phi_p_dot*theta_s_dot*z_outer*z_pp - _x204*_x223 - _x207*_x223*_x7 - _x213*_x96 - _x215*_x220*_x96 - _x248*_x308 - _x27*g - _x28*g - _x293*_x316 - _x299*_x309 - _x302 - _x303 - _x304*phi_p_dot - _x306*_x75 - _x306*_x87 - _x307*_x74 - _x307 - _x309*_x80 - _x31*g - _x310*_x96 - _x311*_x74 - _x311 - _x319*_x83 - _x321*_x81 - b55*theta_s_dot - c55*theta_s,  # theta_s
            Ixx_pend*_x13*_x18*_x187*_x51*_x72 + Ixx_pend*_x13*_x18*_x190*_x70 + Ixx_pend*_x17*_x187*_x68*_x7*_x8 + Ixx_pend*_x17*_x68*_x8*phi_p_dot*phi_s_dot + Ixx_pend*_x2*_x7*_x74*phi_s_dot*theta_s_dot + Ixx_pend*_x2*_x74*phi_p_dot*theta_s_dot + Iyy_pend*_x17*_x8*phi_p_dot*phi_s_dot + Iyy_pend*_x2*_x7*phi_s_dot*theta_s_dot + 2*Izz_pend*_x13*_x17*_x18*_x2*_x8*phi_s_dot*theta_s_dot + Izz_pend*_x13*_x18*_x185 + Izz_pend*_x13*_x18*_x187*_x49 + 2*Izz_pend*_x13*_x18*_x7*phi_p_dot*phi_s_dot + Izz_pend*_x17*_x187*_x7*_x74*_x8 + Izz_pend*_x17*_x74*_x8*phi_p_dot*phi_s_dot + Izz_pend*_x2*_x68*_x7*phi_s_dot*theta_s_dot + Izz_pend*_x2*_x68*phi_p_dot*theta_s_dot + _x1*_x18*_x7*_x8*g*m_pend*z_pend - _x100*_x305*_x74 - _x100*_x306*_x74 - _x12*_x333*_x84 - _x12*_x38*g + _x13*_x17*_x187*_x7*m_pend*z_pend*z_pp + _x13*_x18*_x187*_x51*_x72*_x77*m_pend + _x13*_x18*_x190*_x70*_x77*m_pend - _x141*_x215 - _x142*_x324 - _x143*_x324 - 2*_x151*_x324 - _x154*_x215 - _x155*_x324 + _x17*_x18*_x187*_x7*_x8*m_pend*x_pp*z_pend + _x17*_x187*_x68*_x7*_x77*_x8*m_pend + _x17*_x68*_x77*_x8*m_pend*phi_p_dot*phi_s_dot + _x17*_x77*_x8*m_pend*phi_p_dot*phi_s_dot - _x174*_x323 - _x175*_x190 - _x175*_x309 - _x176*_x185 - _x177*_x185 + _x18*_x187*_x2*m_pend*y_pp*z_pend - _x18*_x328*_x8 - _x199*_x223 + _x2*_x7*_x74*_x77*m_pend*phi_s_dot*theta_s_dot + _x2*_x7*_x77*m_pend*phi_s_dot*theta_s_dot + _x2*_x74*_x77*m_pend*phi_p_dot*theta_s_dot - _x215*_x75 - _x215*_x78 - _x253*_x305 - _x253*_x306 - _x277*_x327 - _x288*_x305 - _x288*_x306 - _x292*_x326 - _x300*_x333 - _x322*_x53 - _x322*_x79 - _x322*_x98 - _x327*_x93 - _x332*theta_p_dot - _x333*_x95 - _x334 - _x35*g - c_pto_theta_p*theta_p_dot,  # theta_p
            _x100*_x341 - _x101*_x13*_x238 + _x109*_x3*_x344 + _x112*_x341 - _x14*_x326 - _x14*_x328 + _x141*_x202 + _x141*_x245 - _x141*_x285 + _x154*_x202 + _x154*_x245 + _x16*_x340 + _x162*_x202 + _x163*_x202 + _x164*_x202 + _x165*_x202 + _x166*_x202 + _x167*_x202 + _x169*_x202 - _x174*_x205 + _x176*_x205 + _x177*_x205 - _x187*_x228 - _x187*_x250 + _x201*_x313 + _x201*_x318 - _x202*_x275 - _x202*_x297 + _x202*_x75 - _x202*_x97 - _x207*_x222 + _x224 - _x233*_x87 + _x234 + _x238*_x312 + _x238*_x317 + _x245*_x75 - _x246*_x74 + _x246 - _x251 - _x252 + _x253*_x284 - _x253*_x341 - _x258 + _x259*_x341 - _x261 - _x262 - _x264 - _x266 + _x277*_x338 - _x277*_x348 + _x278 + _x279 + _x280*_x74 - _x280 + _x284*_x288 - _x285*_x75 + _x294*_x341 - _x298*_x346 - _x301*_x345 + _x304*theta_s_dot - _x325*_x4 - _x335 - _x336 - _x337*_x70 + _x337 + _x338*_x93 - _x338*_x94 - _x339*_x68 + _x339*_x74 - _x339 - _x342*_x74 + _x342 - _x343*_x93 + _x343*_x94 - _x346*_x54 - _x347*_x4 - _x348*_x93 + _x348*_x94 + _x348*_x95 - _x350*phi_p_dot + _x43*g + _x44*g + _x46*g - c_pto_phi_p*phi_p_dot,  # phi_p
        ],
        "kinetic_energy": I55*_x354 + _x10*_x364 - _x100*_x210 + _x102*_x187 + _x103*_x354 + _x104*_x187*_x370*_x72 + _x105*_x360 + _x107*_x201 + _x108*_x201 + _x109*_x207*_x365 - _x11*_x364 + _x111*_x201 - _x112*_x210 + _x113*_x201 + _x114*_x201 + _x115*_x201 + _x116*_x201 - _x117*_x201 - _x118*_x201 - _x12*_x344*_x91 + _x120*_x201 + _x122*_x201 + _x123*_x201 - _x124*_x201 + _x125*_x201 + _x126*_x201 - _x127*_x201 - _x128*_x201 - _x130*_x201 - _x131*_x201 - _x132*_x201 - _x134*_x207 - _x135*_x207 - _x136*_x207 - _x137*_x207 + _x139*_x196 + _x14*_x199*_x80 + _x140*_x196 + _x141*_x362 + _x142*_x196 + _x143*_x196 + _x145*_x196 + _x146*_x215 - _x148*_x196 - _x149*_x196 + _x151*_x196 + _x153*_x196 + _x154*_x362 + _x155*_x196 - _x156*_x196 - _x157*_x196 - _x158*_x196 - _x16*_x364 + _x160*_x196 + _x162*_x354 + _x163*_x354 + _x164*_x354 + _x167*_x354 + _x168*_x190*_x370 + _x169*_x354 - _x171*_x210 + _x174*_x215 - _x176*_x215 - _x177*_x215 + _x181*_x363 + _x182*_x362 + _x185*_x355 + _x187*_x30*_x84 - _x187*_x56 - _x187*_x67 - _x190*_x356 - _x190*_x357 - _x190*_x365 + _x190*_x367 + _x195*_x357 + _x207*_x274 - _x21*_x364 + _x210*_x365*_x8 + _x22*_x364 - _x24*_x364 + _x27*_x352 + _x28*_x352 + _x3*_x320 - _x3*_x347 - _x309*_x365 + _x31*_x352 + _x316*_x367 - _x32*_x352 - _x320*_x83 + _x321 + _x323*_x372*_x68 - _x326 - _x328 + _x347*_x83 + _x35*_x368 + _x351*_x352 + _x352*_x353 - _x352*_x36 - _x354*_x78 - _x354*_x87 + _x354*a55 + _x356*_x371 + _x357*_x371 + _x359*a33 + _x359*m_ship + _x360*_x50 + _x360*_x52 - _x360*_x53 - _x360*_x54 - _x360*_x55 + _x360*_x69 + _x360*_x73 + _x360*_x76 - _x360*_x79 + _x360*_x88 + _x360*_x89 + _x360*_x90 + _x360*_x99 + _x360*a44 + _x361*_x8 - _x361 + _x362*_x75 + _x362*_x87 + _x363*_x78 - _x364*_x5 - _x366*_x43 - _x366*_x44 - _x366*_x46 - _x366*_x47 + _x369*_x38 - _x369*_x40 + _x373*_x93 - _x373*_x94,
        "potential_energy": -_x186*g - _x189*_x340 - _x192*_x340 - _x194*g + _x219*g + _x3*_x376*g + _x374*z_s + _x375*theta_s + _x376*_x45*g + (1/2)*c33*z_s**2 + (1/2)*c44*phi_s**2 + (1/2)*c55*theta_s**2,
        "outputs":
        [
            -_x377*theta_p_dot,  # tau_pto_theta_p
            _x378,  # P_pto_theta_p
            _x380,  # P_elec_theta_p
            _x383,  # P_load_theta_p
            _x384,  # P_friction_theta_p
            -_x385*phi_p_dot,  # tau_pto_phi_p
            _x386,  # P_pto_phi_p
            _x388,  # P_elec_phi_p
            _x389,  # P_load_phi_p
            _x390,  # P_friction_phi_p
            _x378 + _x386,  # P_pto
            _x380 + _x388,  # P_elec
            _x383 + _x389,  # P_load
            _x384 + _x390,  # P_friction
            _x63 + _x84 + z_pend*(_x13*_x17*_x8 - _x29),  # cg_x
            _x1*y_pp - _x144*_x6 + _x272*_x6 + z_pend*(-_x15 - _x20 - _x23*_x9),  # cg_y
            _x1*_x144 - _x1*_x272 + _x6*y_pp + z_pend*(_x13*_x376 - _x193 + _x218) + z_s,  # cg_z
            _x13*_x17*_x391*_x7*_x8*m_pend*z_pend + _x17*_x391*_x395*_x7*m_outer*z_outer + _x17*_x391*_x395*_x7*m_pend*z_pend + _x17*_x391*_x396*_x7*m_outer*z_outer + _x17*_x391*_x396*_x7*m_pend*z_pend + _x17*_x391*_x7*_x8*m_outer*z_outer - _x18*_x394 - _x282*_x392 - _x282*_x393 - _x395*_x399 - _x395*_x401 - _x395*_x402 - _x396*_x399 - _x396*_x401 - _x396*_x402,  # cg_shift_x
            -_x395*_x403 - _x395*_x404 - _x396*_x403 - _x396*_x404,  # cg_shift_y
            _x152*_x397 - _x394*_x395 - _x394*_x396 + _x395*_x406 - _x395*_x407 + _x395*_x408 + _x395*_x409 + _x396*_x406 - _x396*_x407 + _x396*_x408 + _x396*_x409 - _x398 + _x405*_x8 - _x405 - _x406,  # cg_shift_z
            F3*z_s_dot + F4*phi_s_dot + F5*theta_s_dot,  # P_wave
            _x412,  # P_hull
            F3*z_s_dot + F4*phi_s_dot + F5*theta_s_dot - _x412,  # P_base
        ],
        "constraints":
        [
            _x0,
            I44 + a44,
            _x0*_x170 - (_x351 + _x353)**2,
            I44 + I55 - I66,
            -I44 + I55 + I66,
            I44 - I55 + I66,
            -m_outer - m_pend + m_ship,
            -_x414 - _x415 - _x416 - _x417 - _x418 + _x419 + _x420 + _x421 + _x422 - _x423*m_outer - _x423*m_pend - _x436 - _x447,
            -_x436 + _x438 + _x439 + _x440 + _x441 - _x442 - _x443 - _x444 - _x445 - _x446 - _x448*m_outer - _x448*m_pend - _x449,
            -_x12*_x62 + _x425 + _x426 + _x428 + _x429 - _x431 - _x432 - _x433 - _x434 - _x435 - _x447 - _x449 - _x450*m_outer - _x450*m_pend - _x58*m_ship - _x60*m_ship + _x77*m_outer*m_pend - _x78*m_ship + _x86*m_outer*m_pend - _x87*m_ship,
            _x451,
            _x452,
            _x453,
            _x451*_x452,
            _x452*_x453,
            _x451*_x453,
            -1/8*Ixx_pend**3 - 1/4*Ixx_pend*Iyy_pend*Izz_pend - 1/8*Iyy_pend**3 - 1/8*Izz_pend**3 + _x454*_x455 + _x454*_x459 + _x455*_x456 + _x456*_x458 + _x457*_x458 + _x457*_x459,
            _x460,
            _x461,
            _x462,
            _x460*_x461,
            _x461*_x462,
            _x460*_x462,
            -1/8*Ixx_outer**3 - 1/4*Ixx_outer*Iyy_outer*Izz_outer - 1/8*Iyy_outer**3 - 1/8*Izz_outer**3 + _x463*_x464 + _x463*_x468 + _x464*_x465 + _x465*_x467 + _x466*_x467 + _x466*_x468,
        ],
        "singularities":
        [],
    }
