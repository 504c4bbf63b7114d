# gimbalsym-artefact model=ship_full_gimbal gimbalsym=0.1.0 casadi=3.8
# DO NOT EDIT: regenerate with `gimbalsym regenerate ship_full_gimbal`
# source-sha256: 835298dc1be70f1b4eb6e2132d8c566e34c40b4aae6cd706d66660e9ac64cc3d
# content-sha256: bd1ae64bce8bb7c2354893e870d13cfbf230ed220b8534ff3e6b7ce114895ede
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
                {'name': 'Ixy_outer',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component xy of the outer gimbal body about '
                                'its CG (own axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'Ixy_pend',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component xy of the pendulum body about its CG '
                                '(own axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'Ixz_outer',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component xz of the outer gimbal body about '
                                'its CG (own axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'Ixz_pend',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component xz of the pendulum body about its CG '
                                '(own axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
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
                {'name': 'Iyz_outer',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component yz of the outer gimbal body about '
                                'its CG (own axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'Iyz_pend',
                 'unit': 'kg*m^2',
                 'description': 'inertia tensor component yz of the pendulum body about its CG '
                                '(own axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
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
                {'name': 'x_outer',
                 'unit': 'm',
                 'description': 'CG x-offset of the outer gimbal body from the pivot (own '
                                'axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'x_pend',
                 'unit': 'm',
                 'description': 'CG x-offset of the pendulum body from the pivot (own axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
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
                {'name': 'y_outer',
                 'unit': 'm',
                 'description': 'CG y-offset of the outer gimbal body from the pivot (own '
                                'axes)',
                 'default': 0.0,
                 'lower': None,
                 'upper': None,
                 'lower_inclusive': False,
                 'upper_inclusive': True},
                {'name': 'y_pend',
                 'unit': 'm',
                 'description': 'CG y-offset of the pendulum body from the pivot (own axes)',
                 'default': 0.0,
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
                                 'x_outer',
                                 'x_pend',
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
                                 'y_outer',
                                 'y_pend',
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
                  'parameters': ['Ixx_pend', 'Ixy_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: 2x2 minor (1,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_pend', 'Iyy_pend', 'Iyz_pend', 'Izz_pend']},
                 {'description': 'pendulum: 2x2 minor (0,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_pend', 'Ixz_pend', 'Iyy_pend', 'Izz_pend']},
                 {'description': 'pendulum: det of the second-moment tensor >= 0',
                  'parameters': ['Ixx_pend',
                                 'Ixy_pend',
                                 'Ixz_pend',
                                 'Iyy_pend',
                                 'Iyz_pend',
                                 'Izz_pend']},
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
                  'parameters': ['Ixx_outer', 'Ixy_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: 2x2 minor (1,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_outer', 'Iyy_outer', 'Iyz_outer', 'Izz_outer']},
                 {'description': 'outer body: 2x2 minor (0,2) of the second-moment tensor >= 0',
                  'parameters': ['Ixx_outer', 'Ixz_outer', 'Iyy_outer', 'Izz_outer']},
                 {'description': 'outer body: det of the second-moment tensor >= 0',
                  'parameters': ['Ixx_outer',
                                 'Ixy_outer',
                                 'Ixz_outer',
                                 'Iyy_outer',
                                 'Iyz_outer',
                                 'Izz_outer']}],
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
    Ixy_outer = p[5]
    Ixy_pend = p[6]
    Ixz_outer = p[7]
    Ixz_pend = p[8]
    Iyy_outer = p[9]
    Iyy_pend = p[10]
    Iyz_outer = p[11]
    Iyz_pend = p[12]
    Izz_outer = p[13]
    Izz_pend = p[14]
    J_gen = p[15]
    N_gear = p[16]
    R_load_phi_p = p[17]
    R_load_theta_p = p[18]
    R_t = p[19]
    a33 = p[20]
    a35 = p[21]
    a44 = p[22]
    a53 = p[23]
    a55 = p[24]
    b33 = p[25]
    b35 = p[26]
    b44 = p[27]
    b53 = p[28]
    b55 = p[29]
    c33 = p[30]
    c35 = p[31]
    c44 = p[32]
    c53 = p[33]
    c55 = p[34]
    c_pto_phi_p = p[35]
    c_pto_theta_p = p[36]
    c_visc_phi_p = p[37]
    c_visc_theta_p = p[38]
    eta_gear = p[39]
    friction_width = p[40]
    g = p[41]
    k_n = p[42]
    m_outer = p[43]
    m_pend = p[44]
    m_ship = p[45]
    n_gen_phi_p = p[46]
    n_gen_theta_p = p[47]
    tau_c_phi_p = p[48]
    tau_c_theta_p = p[49]
    x_outer = p[50]
    x_pend = p[51]
    x_pp = p[52]
    y_outer = p[53]
    y_pend = p[54]
    y_pp = p[55]
    z_outer = p[56]
    z_pend = p[57]
    z_pp = p[58]
    _x0 = sin(phi_s)
    _x1 = _x0**2
    _x2 = sin(theta_s)
    _x3 = _x2**2
    _x4 = cos(phi_s)
    _x5 = _x4**2
    _x6 = _x3*_x5
    _x7 = cos(theta_s)
    _x8 = _x7**2
    _x9 = _x5*_x8
    _x10 = _x1 + _x6 + _x9
    _x11 = cos(phi_p)
    _x12 = _x0*_x11
    _x13 = sin(phi_p)
    _x14 = _x4*_x7
    _x15 = _x12 + _x13*_x14
    _x16 = _x15**2
    _x17 = _x0*_x13
    _x18 = _x11*_x4*_x7 - _x17
    _x19 = sin(theta_p)
    _x20 = _x2*_x4
    _x21 = _x19*_x20
    _x22 = cos(theta_p)
    _x23 = _x17*_x22
    _x24 = _x22*_x7
    _x25 = _x11*_x4
    _x26 = _x24*_x25
    _x27 = _x21 - _x23 + _x26
    _x28 = _x17*_x19
    _x29 = _x20*_x22
    _x30 = _x11*_x19*_x4*_x7 - _x28 - _x29
    _x31 = _x7*y_outer
    _x32 = _x7*y_pp
    _x33 = _x31 + _x32
    _x34 = _x2*y_outer
    _x35 = _x2*y_pp
    _x36 = -_x34 - _x35
    _x37 = _x2*x_outer
    _x38 = _x7*z_outer
    _x39 = -_x38
    _x40 = _x2*x_pp
    _x41 = _x7*z_pp
    _x42 = _x40 - _x41
    _x43 = _x37 + _x39 + _x42
    _x44 = _x7*y_pend
    _x45 = _x32 + _x44
    _x46 = _x2*y_pend
    _x47 = -_x35 - _x46
    _x48 = _x2*x_pend
    _x49 = _x7*z_pend
    _x50 = _x42 + _x48 - _x49
    _x51 = _x11*_x34
    _x52 = _x13*_x2*z_outer - _x35 - _x51
    _x53 = _x11*_x41
    _x54 = _x11*_x37 + _x11*_x40 + _x13*_x32 + _x39 - _x53
    _x55 = _x11*_x32
    _x56 = _x13*_x41
    _x57 = _x13*_x37
    _x58 = _x13*_x40
    _x59 = _x31 + _x55 + _x56 - _x57 - _x58
    _x60 = _x19*x_pend
    _x61 = _x22*_x49
    _x62 = _x11*z_pend
    _x63 = _x19*_x2
    _x64 = _x62*_x63
    _x65 = _x11*_x2*_x22*x_pend + _x11*_x2*x_pp + _x13*_x7*y_pp - _x53 - _x60*_x7 - _x61 - _x64
    _x66 = _x22*_x44
    _x67 = _x19*_x35
    _x68 = _x13*_x48
    _x69 = _x11*_x19
    _x70 = _x22*_x55
    _x71 = _x22*_x56
    _x72 = _x22*_x58
    _x73 = _x46*_x69 + _x66 + _x67 - _x68 + _x70 + _x71 - _x72
    _x74 = _x19*_x44
    _x75 = _x13*_x2
    _x76 = _x75*z_pend
    _x77 = _x22*_x35
    _x78 = _x19*_x55
    _x79 = _x19*_x56
    _x80 = _x19*_x58
    _x81 = _x11*_x22
    _x82 = -_x46*_x81 + _x74 + _x76 - _x77 + _x78 + _x79 - _x80
    _x83 = -m_outer*(_x0*_x43 + _x14*_x33 - _x20*_x36) + m_outer*(_x15*_x54 + _x18*_x59 - _x20*_x52) - m_pend*(_x0*_x50 + _x14*_x45 - _x20*_x47) + m_pend*(_x15*_x65 + _x27*_x73 + _x30*_x82)
    _x84 = _x13*y_outer
    _x85 = _x11*z_outer
    _x86 = _x84 + _x85 + z_pp
    _x87 = _x13*x_outer
    _x88 = _x13*x_pp
    _x89 = -_x87 - _x88
    _x90 = _x11*x_outer
    _x91 = _x11*x_pp
    _x92 = -_x90 - _x91
    _x93 = _x13*_x22
    _x94 = _x13*_x19*z_pend - _x88 - _x93*x_pend
    _x95 = _x22*z_pp
    _x96 = _x93*y_pend
    _x97 = _x19*_x91
    _x98 = _x62 + _x95 + _x96 - _x97
    _x99 = _x11*x_pend
    _x100 = _x19*z_pp
    _x101 = _x22*_x91
    _x102 = _x13*_x19
    _x103 = _x102*y_pend
    _x104 = -_x100 - _x101 - _x103 - _x99
    _x105 = z_outer + z_pp
    _x106 = -x_outer - x_pp
    _x107 = z_pend + z_pp
    _x108 = -x_pend - x_pp
    _x109 = -m_outer*(-_x105*_x20 + _x106*_x14) + m_outer*(_x15*_x89 + _x18*_x92 - _x20*_x86) - m_pend*(-_x107*_x20 + _x108*_x14) + m_pend*(_x104*_x27 + _x15*_x94 + _x30*_x98)
    _x110 = m_pend*(_x27*x_pend - _x30*z_pend)
    _x111 = _x22*z_pend
    _x112 = -_x111 - _x60
    _x113 = _x22*y_pend
    _x114 = _x19*y_pend
    _x115 = m_outer*(-_x15*z_outer + _x18*y_outer) + m_pend*(_x112*_x15 + _x113*_x27 + _x114*_x30)
    _x116 = I44*_x8
    _x117 = I66*_x3
    _x118 = Ixx_outer*_x7
    _x119 = Ixz_outer*_x2
    _x120 = Ixx_pend*_x7
    _x121 = Ixz_pend*_x2
    _x122 = Ixz_outer*_x7
    _x123 = Izz_outer*_x2
    _x124 = Ixz_pend*_x7
    _x125 = Izz_pend*_x2
    _x126 = Ixy_outer*_x75
    _x127 = _x11*_x119
    _x128 = _x118 + _x126 + _x127
    _x129 = Ixy_outer*_x7
    _x130 = Iyy_outer*_x75
    _x131 = Iyz_outer*_x2
    _x132 = _x11*_x131
    _x133 = _x13*_x131
    _x134 = _x11*_x123
    _x135 = _x11*_x2
    _x136 = Ixy_pend*_x24
    _x137 = Iyy_pend*_x75
    _x138 = _x19*_x7
    _x139 = Iyz_pend*_x138
    _x140 = Ixy_pend*_x11
    _x141 = _x140*_x63
    _x142 = Iyz_pend*_x11
    _x143 = _x2*_x22
    _x144 = _x142*_x143
    _x145 = _x135*_x19
    _x146 = _x145 + _x24
    _x147 = Ixx_pend*_x24
    _x148 = Ixy_pend*_x75
    _x149 = _x124*_x19
    _x150 = Ixx_pend*_x145
    _x151 = _x11*_x2*_x22 - _x138
    _x152 = Ixz_pend*_x24
    _x153 = Iyz_pend*_x2
    _x154 = _x13*_x153
    _x155 = Izz_pend*_x138
    _x156 = _x121*_x69
    _x157 = Ixy_pend*_x7
    _x158 = Ixy_outer*_x11
    _x159 = Ixz_outer*_x13
    _x160 = _x158 - _x159
    _x161 = Iyy_outer*_x11
    _x162 = Iyz_outer*_x13
    _x163 = _x161 - _x162
    _x164 = Iyz_outer*_x11
    _x165 = Izz_outer*_x13
    _x166 = _x164 - _x165
    _x167 = Iyy_pend*_x11
    _x168 = Ixy_pend*_x102 + Iyz_pend*_x93 - _x167
    _x169 = -_x168
    _x170 = Ixx_pend*_x102
    _x171 = Ixz_pend*_x22
    _x172 = _x13*_x171
    _x173 = Ixy_pend*_x11 - _x170 - _x172
    _x174 = Ixz_pend*_x19
    _x175 = _x13*_x174
    _x176 = Izz_pend*_x93
    _x177 = Iyz_pend*_x11 - _x175 - _x176
    _x178 = -_x129 - _x131 + _x135*_x166 + _x146*_x173 + _x151*_x177 - _x153 - _x157 + _x160*_x7 + _x163*_x75 + _x169*_x75 - m_outer*(_x105*_x36 + _x106*_x33) + m_outer*(_x52*_x86 + _x54*_x89 + _x59*_x92) - m_pend*(_x107*_x47 + _x108*_x45) + m_pend*(_x104*_x73 + _x65*_x94 + _x82*_x98)
    _x179 = -Ixy_pend*_x146 - Iyz_pend*_x151 - _x137 + m_pend*(_x73*x_pend - _x82*z_pend)
    _x180 = Ixx_pend*_x22
    _x181 = -_x174 + _x180
    _x182 = Izz_pend*_x19
    _x183 = _x171 - _x182
    _x184 = Ixy_pend*_x22
    _x185 = Iyz_pend*_x19
    _x186 = _x184 - _x185
    _x187 = _x128 + _x146*_x181 + _x151*_x183 + _x186*_x75 + m_outer*(-_x54*z_outer + _x59*y_outer) + m_pend*(_x112*_x65 + _x113*_x73 + _x114*_x82)
    _x188 = -I55
    _x189 = _x168 + m_pend*(_x104*x_pend - _x98*z_pend)
    _x190 = -_x102*_x181 + _x11*_x186 + _x160 - _x183*_x93 + m_outer*(-_x89*z_outer + _x92*y_outer) + m_pend*(_x104*_x113 + _x112*_x94 + _x114*_x98)
    _x191 = N_gear**2
    _x192 = J_gen*_x191
    _x193 = _x192*n_gen_theta_p
    _x194 = x_pend**2
    _x195 = z_pend**2
    _x196 = -_x184 + _x185 + m_pend*(_x113*x_pend - _x114*z_pend)
    _x197 = _x192*n_gen_phi_p
    _x198 = y_outer**2
    _x199 = z_outer**2
    _x200 = y_pend**2
    _x201 = _x19**2
    _x202 = _x22**2
    _x203 = b35*theta_s_dot
    _x204 = c35*theta_s
    _x205 = phi_s_dot*z_s_dot
    _x206 = _x205*_x4
    _x207 = _x206*_x3 + _x206*_x8 - _x4*phi_s_dot*z_s_dot
    _x208 = theta_s_dot**2
    _x209 = _x208*z_outer
    _x210 = phi_s_dot**2
    _x211 = _x210*_x8
    _x212 = _x211*z_outer
    _x213 = _x208*z_pp
    _x214 = _x211*z_pp
    _x215 = -_x2*_x210*_x7*x_pp + _x213 + _x214
    _x216 = _x2*_x210*_x7*x_outer - _x209 - _x212 - _x215
    _x217 = _x208*x_outer
    _x218 = _x210*_x3
    _x219 = _x218*x_outer
    _x220 = _x208*x_pp
    _x221 = _x218*x_pp
    _x222 = -_x2*_x210*_x7*z_pp + _x220 + _x221
    _x223 = _x2*_x210*_x7*z_outer - _x217 - _x219 - _x222
    _x224 = _x210*y_outer
    _x225 = _x224*_x8
    _x226 = _x224*_x3
    _x227 = _x210*y_pp
    _x228 = _x227*_x8
    _x229 = _x227*_x3
    _x230 = -2*_x2*phi_s_dot*theta_s_dot*z_pp + _x207 + _x228 + _x229 - 2*_x7*phi_s_dot*theta_s_dot*x_pp
    _x231 = 2*_x2*phi_s_dot*theta_s_dot*z_outer - _x225 - _x226 - _x230 + 2*_x7*phi_s_dot*theta_s_dot*x_outer
    _x232 = _x208*z_pend
    _x233 = _x211*z_pend
    _x234 = _x2*_x210*_x7*x_pend - _x215 - _x232 - _x233
    _x235 = _x208*x_pend
    _x236 = _x218*x_pend
    _x237 = _x2*_x210*_x7*z_pend - _x222 - _x235 - _x236
    _x238 = _x211*y_pend
    _x239 = _x218*y_pend
    _x240 = 2*_x2*phi_s_dot*theta_s_dot*z_pend - _x230 - _x238 - _x239 + 2*_x7*phi_s_dot*theta_s_dot*x_pend
    _x241 = phi_p_dot**2
    _x242 = _x34*phi_s_dot
    _x243 = _x242*theta_s_dot
    _x244 = _x38*phi_s_dot
    _x245 = 2*phi_p_dot
    _x246 = _x11**2
    _x247 = _x11*_x208
    _x248 = _x87*theta_s_dot
    _x249 = _x7*phi_s_dot
    _x250 = 2*_x249
    _x251 = _x88*theta_s_dot
    _x252 = theta_s_dot*z_pp
    _x253 = _x75*phi_s_dot
    _x254 = _x13**2
    _x255 = _x13*theta_s_dot
    _x256 = _x2*phi_s_dot
    _x257 = 2*_x256
    _x258 = _x218*_x254
    _x259 = _x11*_x13*_x210*_x3*y_outer + _x11*_x2*_x210*_x7*x_outer + _x11*_x2*_x210*_x7*x_pp - _x11*_x213 - _x11*_x214 - _x13*_x206 + _x13*_x210*_x3*y_pp + _x13*_x210*_x8*y_pp + _x13*_x3*_x4*phi_s_dot*z_s_dot + _x13*_x4*_x8*phi_s_dot*z_s_dot + _x2*_x246*phi_s_dot*theta_s_dot*y_outer - _x209*_x246 - _x212 - _x241*z_outer - _x243*_x254 - _x243 - _x244*_x245 - _x247*_x84 - _x248*_x250 - _x250*_x251 - 2*_x252*_x253 - _x255*_x257*_x85 - _x258*z_outer
    _x260 = _x13*_x213
    _x261 = _x31*phi_s_dot
    _x262 = -_x11*_x4*phi_s_dot*z_s_dot
    _x263 = _x208*_x254
    _x264 = _x13*_x208
    _x265 = _x11*_x229
    _x266 = _x11*_x228
    _x267 = _x13*_x214
    _x268 = _x205*_x25
    _x269 = _x268*_x3
    _x270 = _x268*_x8
    _x271 = 2*_x11*_x13*_x2*phi_s_dot*theta_s_dot*y_outer + _x11*_x13*_x210*_x3*z_outer + 2*_x11*_x2*phi_s_dot*theta_s_dot*z_pp + 2*_x11*_x7*phi_s_dot*theta_s_dot*x_outer + 2*_x11*_x7*phi_s_dot*theta_s_dot*x_pp + _x13*_x2*_x210*_x7*x_outer + _x13*_x2*_x210*_x7*x_pp + _x2*_x246*phi_s_dot*theta_s_dot*z_outer + _x2*phi_s_dot*theta_s_dot*z_outer - _x225 - _x226*_x246 - _x241*y_outer - _x245*_x261 - _x254*_x256*theta_s_dot*z_outer - _x260 - _x262 - _x263*y_outer - _x264*_x85 - _x265 - _x266 - _x267 - _x269 - _x270
    _x272 = _x32*phi_s_dot
    _x273 = _x272*theta_s_dot
    _x274 = phi_p_dot*z_outer
    _x275 = 2*_x255
    _x276 = theta_s_dot*z_s_dot
    _x277 = _x220*_x254
    _x278 = _x220*_x246
    _x279 = _x0*z_s_dot
    _x280 = _x256*_x279
    _x281 = _x221*_x254
    _x282 = _x221*_x246
    _x283 = _x0*_x2*phi_s_dot*z_s_dot + _x11*_x2*_x210*_x7*z_outer + 2*_x11*_x2*phi_p_dot*phi_s_dot*z_outer + 2*_x11*phi_p_dot*theta_s_dot*y_outer + _x13*_x2*_x210*_x7*y_outer + 2*_x13*_x2*phi_p_dot*phi_s_dot*y_outer - _x14*_x276 + _x2*_x210*_x246*_x7*z_pp + _x2*_x210*_x254*_x7*z_pp - _x217*_x246 - _x217*_x254 - _x219*_x246 - _x219*_x254 - _x246*_x280 + _x246*_x4*_x7*theta_s_dot*z_s_dot + _x246*_x7*phi_s_dot*theta_s_dot*y_pp - _x254*_x280 + _x254*_x4*_x7*theta_s_dot*z_s_dot + _x254*_x7*phi_s_dot*theta_s_dot*y_pp - _x273 - _x274*_x275 - _x277 - _x278 - _x281 - _x282
    _x284 = theta_p_dot**2
    _x285 = _x255*phi_p_dot
    _x286 = _x285*z_pend
    _x287 = _x46*phi_s_dot
    _x288 = _x19*theta_s_dot
    _x289 = _x287*_x288
    _x290 = _x201*_x241
    _x291 = _x19*_x241
    _x292 = _x276*_x4
    _x293 = _x201*phi_p_dot
    _x294 = _x49*phi_s_dot
    _x295 = _x19*_x294
    _x296 = _x22*phi_p_dot
    _x297 = 2*_x296
    _x298 = _x275*_x296
    _x299 = _x68*phi_s_dot
    _x300 = _x11*theta_s_dot
    _x301 = 2*_x300
    _x302 = _x299*_x301
    _x303 = _x138*phi_s_dot
    _x304 = _x255*_x257
    _x305 = _x256*phi_p_dot
    _x306 = _x201*_x211
    _x307 = _x202*_x254
    _x308 = _x11*_x211
    _x309 = _x279*phi_s_dot
    _x310 = _x143*_x309
    _x311 = _x24*phi_s_dot
    _x312 = _x275*_x311
    _x313 = _x135*_x210
    _x314 = _x143*_x62*phi_s_dot
    _x315 = _x19*_x255
    _x316 = 2*_x315
    _x317 = _x202*_x246
    _x318 = _x0*_x2*_x22*phi_s_dot*z_s_dot - _x100*_x247 - _x100*_x304 - _x100*_x308 - _x102*_x206 - _x103*_x247 + _x11*_x13*_x19*_x210*_x3*y_pend + 2*_x11*_x13*_x2*_x202*phi_s_dot*theta_s_dot*x_pend + 2*_x11*_x19*_x2*_x210*_x22*_x7*x_pend + _x11*_x19*_x2*_x210*_x7*x_pp + 2*_x11*_x19*_x2*_x22*phi_p_dot*phi_s_dot*x_pend + _x11*_x2*_x202*_x210*_x7*z_pend + _x11*_x2*_x202*phi_p_dot*phi_s_dot*z_pend + _x11*_x2*phi_p_dot*phi_s_dot*z_pend + 2*_x11*_x22*phi_p_dot*theta_s_dot*y_pend + 2*_x11*theta_p_dot*theta_s_dot*x_pend - _x111*_x19*_x211 - _x111*_x291 + _x13*_x19*_x210*_x3*y_pp + _x13*_x19*_x210*_x8*y_pp + _x13*_x19*_x3*_x4*phi_s_dot*z_s_dot + _x13*_x19*_x4*_x8*phi_s_dot*z_s_dot + _x13*_x2*_x210*_x22*_x7*y_pend + 2*_x13*_x2*_x22*phi_p_dot*phi_s_dot*y_pend + 2*_x13*_x2*phi_s_dot*theta_p_dot*x_pend + _x13*_x201*_x7*phi_s_dot*theta_s_dot*z_pend + _x13*_x201*phi_p_dot*theta_s_dot*z_pend + _x13*_x7*phi_s_dot*theta_s_dot*z_pend + _x19*_x2*_x246*phi_s_dot*theta_s_dot*y_pend + _x19*_x208*_x22*_x254*z_pend + _x19*_x210*_x22*_x246*_x3*z_pend + _x2*_x210*_x22*_x246*_x7*z_pp + _x2*_x210*_x22*_x254*_x7*z_pp - _x201*_x305*_x62 - _x201*_x313*_x49 - _x202*_x255*_x294 - _x202*_x286 + _x22*_x246*_x4*_x7*theta_s_dot*z_s_dot + _x22*_x246*_x7*phi_s_dot*theta_s_dot*y_pp + _x22*_x254*_x4*_x7*theta_s_dot*z_s_dot + _x22*_x254*_x7*phi_s_dot*theta_s_dot*y_pp - _x22*_x273 - _x22*_x277 - _x22*_x278 - _x22*_x281 - _x22*_x282 - _x235*_x246 - _x235*_x307 - _x236*_x254 - _x236*_x317 - _x24*_x292 - _x246*_x310 - _x250*_x293*x_pend - 2*_x251*_x303 - _x254*_x289 - _x254*_x310 - _x284*x_pend - _x286 - _x289 - _x290*x_pend - _x295*_x297 - _x298*_x60 - _x302 - _x306*x_pend - _x312*_x60 - _x314*_x316
    _x319 = _x48*phi_s_dot
    _x320 = _x11*phi_p_dot
    _x321 = _x319*_x320
    _x322 = _x249*_x255
    _x323 = _x322*x_pend
    _x324 = _x22*theta_s_dot
    _x325 = _x287*_x324
    _x326 = _x202*_x241
    _x327 = _x22*_x241
    _x328 = _x19*phi_p_dot
    _x329 = _x328*y_pend
    _x330 = _x202*_x245
    _x331 = _x60*phi_p_dot
    _x332 = 2*_x311
    _x333 = 2*_x328
    _x334 = _x210*_x75
    _x335 = _x138*_x292
    _x336 = _x64*phi_s_dot
    _x337 = _x210*_x7
    _x338 = _x210*_x41
    _x339 = _x246*_x63
    _x340 = _x201*_x246
    _x341 = _x0*_x19*_x2*_x246*phi_s_dot*z_s_dot + _x0*_x19*_x2*_x254*phi_s_dot*z_s_dot + 2*_x11*_x13*_x2*_x201*phi_s_dot*theta_s_dot*z_pend + _x11*_x13*_x210*_x22*_x3*y_pend + _x11*_x2*_x202*_x210*_x7*x_pend + _x11*_x2*_x202*phi_p_dot*phi_s_dot*x_pend + _x11*_x2*_x210*_x22*_x7*x_pp - _x11*_x201*_x337*_x48 + 2*_x11*theta_p_dot*theta_s_dot*z_pend + 2*_x13*_x19*_x22*_x7*phi_s_dot*theta_s_dot*z_pend + 2*_x13*_x19*_x22*phi_p_dot*theta_s_dot*z_pend + 2*_x13*_x2*phi_s_dot*theta_p_dot*z_pend + _x13*_x201*_x7*phi_s_dot*theta_s_dot*x_pend + _x13*_x201*phi_p_dot*theta_s_dot*x_pend + _x13*_x210*_x22*_x3*y_pp + _x13*_x210*_x22*_x8*y_pp + _x13*_x22*_x3*_x4*phi_s_dot*z_s_dot + _x13*_x22*_x4*_x8*phi_s_dot*z_s_dot - _x13*_x287*_x333 + _x13*phi_p_dot*theta_s_dot*x_pend - 2*_x145*_x210*_x61 + _x19*_x208*_x22*_x254*x_pend + _x19*_x208*_x246*x_pp + _x19*_x208*_x254*x_pp + _x19*_x210*_x22*_x246*_x3*x_pend + _x19*_x210*_x246*_x3*x_pp + _x19*_x210*_x254*_x3*x_pp - _x19*_x22*_x302 - _x19*_x246*_x273 - _x19*_x254*_x273 + _x19*_x4*_x7*theta_s_dot*z_s_dot + _x19*_x7*phi_s_dot*theta_s_dot*y_pp + _x2*_x22*_x246*phi_s_dot*theta_s_dot*y_pend - _x201*_x232*_x254 - _x201*_x321 - _x202*_x233 - _x202*_x285*x_pend - _x202*_x323 - _x206*_x93 - _x211*_x22*_x60 - _x218*_x340*z_pend - _x232*_x246 - _x246*_x335 - _x247*_x95 - _x247*_x96 - _x251*_x332 - _x254*_x325 - _x254*_x335 - _x254*_x338*_x63 - _x258*z_pend - _x284*z_pend - _x294*_x330 - _x297*_x336 - _x301*_x329 - _x304*_x62 - _x304*_x95 - _x308*_x95 - _x309*_x63 - _x321 - _x323 - _x325 - _x326*z_pend - _x327*_x60 - _x331*_x332 - _x334*_x74 - _x338*_x339
    _x342 = _x91*theta_s_dot
    _x343 = theta_p_dot*x_pend
    _x344 = 2*_x343
    _x345 = _x17*z_s_dot
    _x346 = _x58*phi_s_dot
    _x347 = _x35*phi_s_dot
    _x348 = _x241*y_pend
    _x349 = _x20*z_s_dot
    _x350 = _x44*phi_s_dot
    _x351 = _x245*_x350
    _x352 = _x102*_x208
    _x353 = _x208*_x93
    _x354 = 2*theta_p_dot
    _x355 = _x55*phi_s_dot
    _x356 = _x355*phi_p_dot
    _x357 = _x56*phi_s_dot
    _x358 = _x357*phi_p_dot
    _x359 = _x256*theta_s_dot
    _x360 = _x263*y_pend
    _x361 = _x25*_x7*z_s_dot
    _x362 = _x361*phi_p_dot
    _x363 = _x239*_x246
    _x364 = _x0*_x13*_x201*_x7*phi_s_dot*z_s_dot + _x0*_x13*_x201*phi_p_dot*z_s_dot + _x0*_x13*_x202*_x7*phi_s_dot*z_s_dot + _x0*_x13*_x202*phi_p_dot*z_s_dot + _x11*_x13*_x19*_x210*_x3*x_pend + 2*_x11*_x13*_x2*_x201*phi_s_dot*theta_s_dot*y_pend + 2*_x11*_x13*_x2*_x202*phi_s_dot*theta_s_dot*y_pend + _x11*_x13*_x210*_x22*_x3*z_pend + _x11*_x2*_x201*phi_s_dot*theta_s_dot*z_pp + _x11*_x2*_x202*phi_s_dot*theta_s_dot*z_pp + _x11*_x2*phi_s_dot*theta_s_dot*z_pp + _x11*_x201*_x7*phi_s_dot*theta_s_dot*x_pp + _x11*_x201*phi_p_dot*theta_s_dot*x_pp + _x11*_x202*_x7*phi_s_dot*theta_s_dot*x_pp + _x11*_x202*phi_p_dot*theta_s_dot*x_pp + 2*_x11*_x22*_x7*phi_s_dot*theta_s_dot*x_pend + _x11*_x4*_x7*phi_p_dot*z_s_dot + _x11*_x7*phi_p_dot*phi_s_dot*y_pp + _x11*_x7*phi_s_dot*theta_s_dot*x_pp - _x111*_x254*_x359 + 2*_x13*_x19*theta_p_dot*theta_s_dot*x_pend + _x13*_x2*_x201*_x210*_x7*x_pp + _x13*_x2*_x201*_x4*theta_s_dot*z_s_dot + _x13*_x2*_x201*phi_p_dot*phi_s_dot*x_pp + _x13*_x2*_x201*phi_s_dot*theta_s_dot*y_pp + _x13*_x2*_x202*_x210*_x7*x_pp + _x13*_x2*_x202*_x4*theta_s_dot*z_s_dot + _x13*_x2*_x202*phi_p_dot*phi_s_dot*x_pp + _x13*_x2*_x202*phi_s_dot*theta_s_dot*y_pp + _x13*_x2*_x210*_x22*_x7*x_pend + 2*_x13*_x22*theta_p_dot*theta_s_dot*z_pend + _x13*_x7*phi_p_dot*phi_s_dot*z_pp + _x19*_x2*_x246*phi_s_dot*theta_s_dot*x_pend + _x19*_x2*phi_s_dot*theta_s_dot*x_pend - _x19*_x334*_x49 + 2*_x19*_x7*phi_s_dot*theta_p_dot*z_pend + 2*_x19*phi_p_dot*theta_p_dot*z_pend + _x2*_x22*_x246*phi_s_dot*theta_s_dot*z_pend + _x2*_x22*phi_s_dot*theta_s_dot*z_pend - _x201*_x238 - _x201*_x260 - _x201*_x265 - _x201*_x266 - _x201*_x267 - _x201*_x269 - _x201*_x270 - _x201*_x348 - _x201*_x351 - _x201*_x356 - _x201*_x358 - _x201*_x360 - _x201*_x362 - _x201*_x363 - _x202*_x238 - _x202*_x260 - _x202*_x265 - _x202*_x266 - _x202*_x267 - _x202*_x269 - _x202*_x270 - _x202*_x348 - _x202*_x351 - _x202*_x356 - _x202*_x358 - _x202*_x360 - _x202*_x362 - _x202*_x363 - _x249*_x345 - _x254*_x288*_x319 - _x255*_x347 - _x255*_x349 - _x262 - _x295*_x301 - _x296*_x344 - _x311*_x344 - _x314*_x354 - _x319*_x354*_x69 - _x342*phi_p_dot - _x345*phi_p_dot - _x346*phi_p_dot - _x352*_x99 - _x353*_x62
    _x365 = m_outer*y_outer
    _x366 = _x25*g
    _x367 = _x0*g
    _x368 = _x38*m_outer
    _x369 = m_pend*y_pend
    _x370 = _x367*m_pend
    _x371 = _x249*theta_s_dot
    _x372 = Iyz_outer*_x208
    _x373 = Ixx_outer*_x359
    _x374 = Iyy_outer*theta_s_dot
    _x375 = _x256*_x374
    _x376 = _x122*phi_s_dot
    _x377 = 2*theta_s_dot
    _x378 = _x123*phi_s_dot
    _x379 = _x378*theta_s_dot
    _x380 = Iyz_outer*_x218
    _x381 = _x2*_x210
    _x382 = Iyz_pend*_x208
    _x383 = Iyy_pend*theta_s_dot
    _x384 = _x124*phi_s_dot
    _x385 = _x125*phi_s_dot
    _x386 = _x385*theta_s_dot
    _x387 = Iyz_pend*_x218
    _x388 = Ixy_outer*_x211
    _x389 = _x129*phi_s_dot
    _x390 = _x133*phi_s_dot
    _x391 = _x11*_x218
    _x392 = _x119*_x13*_x337 - _x129*_x313 - _x13*_x161*_x218 + _x161*_x264 - _x165*_x247 + _x165*_x391 + _x246*_x372 - _x246*_x375 + _x246*_x379 - _x246*_x380 - _x254*_x372 + _x254*_x375 - _x254*_x379 + _x254*_x380 + _x275*_x389 + 4*_x300*_x390 + _x301*_x376 - _x373
    _x393 = Ixx_outer*phi_p_dot
    _x394 = _x119*phi_s_dot
    _x395 = _x394*theta_s_dot
    _x396 = _x162*theta_s_dot
    _x397 = _x118*phi_s_dot
    _x398 = _x13*phi_p_dot
    _x399 = -Ixy_outer*_x208*_x246 + Ixy_outer*_x241 - Ixy_outer*_x258 + 2*Ixy_outer*_x7*phi_p_dot*phi_s_dot + Ixz_outer*_x11*_x13*_x208 + Ixz_outer*_x2*_x254*phi_s_dot*theta_s_dot + Iyy_outer*_x11*_x7*phi_s_dot*theta_s_dot + Iyy_outer*_x11*phi_p_dot*theta_s_dot + Iyy_outer*_x13*_x2*_x210*_x7 + Iyy_outer*_x13*_x2*phi_p_dot*phi_s_dot + Iyz_outer*_x11*_x2*_x210*_x7 + 2*Iyz_outer*_x11*_x2*phi_p_dot*phi_s_dot + Izz_outer*_x11*_x7*phi_s_dot*theta_s_dot - Izz_outer*_x300*phi_p_dot - _x118*_x334 - _x158*_x304 - _x159*_x391 - _x245*_x396 - _x246*_x395 - _x253*_x393 - _x300*_x393 - _x300*_x397 - _x378*_x398 + _x388 - _x395
    _x400 = Ixy_outer*theta_s_dot
    _x401 = _x256*_x400
    _x402 = _x164*theta_s_dot
    _x403 = _x134*phi_s_dot
    _x404 = Ixz_outer*_x211
    _x405 = _x13*_x301
    _x406 = Ixx_outer*_x11*_x2*_x210*_x7 + Ixx_outer*_x11*_x2*phi_p_dot*phi_s_dot + Ixy_outer*_x11*_x13*_x210*_x3 + Ixy_outer*_x2*_x246*phi_s_dot*theta_s_dot + Ixz_outer*_x208*_x254 + Ixz_outer*_x210*_x246*_x3 - Ixz_outer*_x241 + Iyy_outer*_x11*_x2*phi_p_dot*phi_s_dot + Iyy_outer*_x13*_x7*phi_s_dot*theta_s_dot + Izz_outer*_x13*_x7*phi_s_dot*theta_s_dot + Izz_outer*_x13*phi_p_dot*theta_s_dot - _x133*_x337 - _x134*_x337 - _x158*_x264 - _x245*_x376 - _x245*_x390 - _x245*_x402 - _x254*_x401 - _x255*_x393 - _x255*_x397 - _x374*_x398 - _x394*_x405 - _x401 - _x403*phi_p_dot - _x404
    _x407 = _x184*_x359
    _x408 = _x140*theta_s_dot
    _x409 = _x142*theta_s_dot
    _x410 = _x147*phi_s_dot
    _x411 = _x148*phi_s_dot
    _x412 = _x154*phi_s_dot
    _x413 = _x135*phi_s_dot
    _x414 = _x120*phi_s_dot
    _x415 = _x153*phi_s_dot
    _x416 = Ixz_pend*_x211
    _x417 = _x180*_x19
    _x418 = _x182*_x22
    _x419 = _x138*_x210
    _x420 = _x210*_x24
    _x421 = _x121*phi_s_dot
    _x422 = _x421*_x69
    _x423 = _x125*_x337
    _x424 = Ixz_pend*_x218
    _x425 = _x218*_x246
    _x426 = -Ixx_pend*_x11*_x2*_x202*_x210*_x7 - Ixx_pend*_x11*_x2*_x202*phi_p_dot*phi_s_dot - Ixx_pend*_x13*_x201*_x7*phi_s_dot*theta_s_dot - Ixx_pend*_x13*_x201*phi_p_dot*theta_s_dot - Ixx_pend*_x19*_x208*_x22*_x254 - Ixx_pend*_x19*_x210*_x22*_x246*_x3 + Ixx_pend*_x202*_x285 + Ixx_pend*_x293*_x413 - Ixy_pend*_x11*_x13*_x210*_x22*_x3 - Ixy_pend*_x2*_x22*_x246*phi_s_dot*theta_s_dot - 2*Ixz_pend*_x11*_x13*_x2*_x201*phi_s_dot*theta_s_dot - 4*Ixz_pend*_x13*_x19*_x22*_x7*phi_s_dot*theta_s_dot - 4*Ixz_pend*_x13*_x19*_x22*phi_p_dot*theta_s_dot - Ixz_pend*_x201*_x210*_x8 - Ixz_pend*_x201*_x241 + Ixz_pend*_x201*_x263 - 2*Ixz_pend*_x201*_x7*phi_p_dot*phi_s_dot - Ixz_pend*_x202*_x208*_x254 - Ixz_pend*_x202*_x210*_x246*_x3 + Ixz_pend*_x326 - Iyy_pend*_x11*_x2*phi_p_dot*phi_s_dot - Iyy_pend*_x13*_x7*phi_s_dot*theta_s_dot - Iyz_pend*_x11*_x13*_x19*_x208 - Iyz_pend*_x19*_x2*_x254*phi_s_dot*theta_s_dot - Iyz_pend*_x19*_x2*phi_s_dot*theta_s_dot - 2*Izz_pend*_x11*_x13*_x19*_x2*_x22*phi_s_dot*theta_s_dot - Izz_pend*_x11*_x2*_x201*_x210*_x7 - Izz_pend*_x11*_x2*_x201*phi_p_dot*phi_s_dot - Izz_pend*_x13*_x202*_x7*phi_s_dot*theta_s_dot - Izz_pend*_x13*_x202*phi_p_dot*theta_s_dot - Izz_pend*_x19*_x210*_x22*_x8 - Izz_pend*_x19*_x22*_x241 - 2*Izz_pend*_x19*_x22*_x7*phi_p_dot*phi_s_dot + Izz_pend*_x201*_x285 + Izz_pend*_x201*_x322 + _x102*_x142*_x218 + _x11*_x202*_x423 + _x120*_x201*_x313 + _x140*_x353 + _x148*_x419 + _x154*_x420 + 4*_x156*_x420 + _x180*_x291 + _x202*_x255*_x414 + _x202*_x320*_x385 + _x202*_x405*_x421 + _x202*_x416 + _x211*_x417 + _x246*_x288*_x415 + _x253*_x301*_x417 + _x254*_x407 + _x263*_x418 + 4*_x296*_x422 + _x297*_x409 + _x297*_x412 + _x330*_x384 + _x333*_x408 + _x333*_x410 + _x333*_x411 + _x340*_x424 + _x383*_x398 + _x407 + _x418*_x425
    _x427 = -_x426
    _x428 = Iyy_pend*theta_p_dot
    _x429 = Iyz_pend*_x285
    _x430 = Izz_pend*theta_p_dot
    _x431 = _x174*phi_p_dot
    _x432 = _x180*phi_p_dot
    _x433 = Ixx_pend*_x315
    _x434 = _x324*_x421
    _x435 = _x149*phi_s_dot
    _x436 = _x171*_x255
    _x437 = _x63*phi_s_dot
    _x438 = _x13*_x385
    _x439 = _x140*_x304
    _x440 = _x185*phi_p_dot
    _x441 = _x136*phi_s_dot
    _x442 = _x2*_x337
    _x443 = _x144*phi_s_dot
    _x444 = Ixx_pend*_x11*_x13*_x19*_x208 + Ixx_pend*_x11*_x19*_x2*phi_s_dot*theta_p_dot + Ixx_pend*_x19*_x2*_x254*phi_s_dot*theta_s_dot + Ixx_pend*_x22*_x7*phi_s_dot*theta_p_dot + Ixx_pend*_x22*phi_p_dot*theta_p_dot - Ixx_pend*_x339*phi_s_dot*theta_s_dot + 2*Ixy_pend*_x11*_x19*_x2*_x210*_x22*_x7 + 2*Ixy_pend*_x11*_x19*_x2*_x22*phi_p_dot*phi_s_dot + 2*Ixy_pend*_x11*theta_p_dot*theta_s_dot + 2*Ixy_pend*_x13*_x2*phi_s_dot*theta_p_dot + Ixy_pend*_x201*_x208*_x254 + Ixy_pend*_x201*_x210*_x246*_x3 + Ixy_pend*_x202*_x210*_x8 + Ixy_pend*_x202*_x241 + 2*Ixy_pend*_x202*_x7*phi_p_dot*phi_s_dot - Ixy_pend*_x208*_x246 - Ixy_pend*_x258 - Ixy_pend*_x284 + Ixz_pend*_x11*_x13*_x208*_x22 + 2*Ixz_pend*_x11*_x19*_x7*phi_s_dot*theta_s_dot + 2*Ixz_pend*_x11*_x2*_x22*phi_s_dot*theta_p_dot + Ixz_pend*_x13*_x19*_x2*_x210*_x7 + Ixz_pend*_x2*_x22*_x254*phi_s_dot*theta_s_dot + Iyy_pend*_x11*_x13*_x19*_x210*_x3 + Iyy_pend*_x11*_x22*_x7*phi_s_dot*theta_s_dot + Iyy_pend*_x11*_x22*phi_p_dot*theta_s_dot + Iyy_pend*_x13*_x19*theta_p_dot*theta_s_dot + Iyy_pend*_x13*_x2*_x210*_x22*_x7 + Iyy_pend*_x13*_x2*_x22*phi_p_dot*phi_s_dot + Iyy_pend*_x19*_x2*_x246*phi_s_dot*theta_s_dot + Iyz_pend*_x11*_x2*_x202*_x210*_x7 + Iyz_pend*_x11*_x2*_x202*phi_p_dot*phi_s_dot + Iyz_pend*_x11*_x2*phi_p_dot*phi_s_dot + Iyz_pend*_x13*_x201*_x7*phi_s_dot*theta_s_dot + Iyz_pend*_x13*_x201*phi_p_dot*theta_s_dot + Iyz_pend*_x13*_x7*phi_s_dot*theta_s_dot + Iyz_pend*_x19*_x208*_x22*_x254 + Iyz_pend*_x19*_x210*_x22*_x246*_x3 - Iyz_pend*_x202*_x322 + Izz_pend*_x11*_x22*_x7*phi_s_dot*theta_s_dot + Izz_pend*_x13*_x19*theta_p_dot*theta_s_dot + Izz_pend*_x19*_x2*phi_s_dot*theta_s_dot - Izz_pend*_x296*_x300 - _x142*_x201*_x305 - _x142*_x201*_x442 - _x147*_x334 - _x167*_x352 - _x167*_x437*theta_p_dot - _x170*_x391 - _x172*_x391 - _x184*_x275*_x328 - _x185*_x211*_x22 - _x185*_x327 - _x201*_x439 - _x202*_x429 - _x246*_x434 - _x253*_x432 - _x254*_x383*_x437 - _x296*_x428 - _x296*_x430 - _x296*_x438 - _x300*_x410 - _x300*_x432 - _x311*_x428 - _x311*_x430 - _x316*_x441 - _x316*_x443 - _x332*_x440 - _x354*_x431 - _x354*_x435 - _x354*_x436 - _x385*_x69*theta_p_dot - _x429 - _x433*theta_p_dot - _x434 - _x439
    _x445 = Ixx_pend*_x328
    _x446 = Ixy_pend*_x285
    _x447 = _x171*phi_p_dot
    _x448 = _x182*phi_p_dot
    _x449 = _x152*phi_s_dot
    _x450 = _x385*_x81
    _x451 = _x155*phi_s_dot
    _x452 = 2*Iyz_pend
    _x453 = _x157*phi_s_dot
    _x454 = _x184*_x19
    _x455 = Ixx_pend*_x11*_x19*_x7*phi_s_dot*theta_s_dot + Ixx_pend*_x11*_x2*_x22*phi_s_dot*theta_p_dot + 2*Ixy_pend*_x11*_x13*_x19*_x2*_x22*phi_s_dot*theta_s_dot + Ixy_pend*_x11*_x2*_x201*_x210*_x7 + Ixy_pend*_x11*_x2*_x201*phi_p_dot*phi_s_dot + Ixy_pend*_x11*_x2*phi_p_dot*phi_s_dot + Ixy_pend*_x13*_x202*_x7*phi_s_dot*theta_s_dot + Ixy_pend*_x13*_x202*phi_p_dot*theta_s_dot + Ixy_pend*_x13*_x7*phi_s_dot*theta_s_dot + Ixy_pend*_x19*_x210*_x22*_x8 + Ixy_pend*_x19*_x22*_x241 + 2*Ixy_pend*_x19*_x22*_x7*phi_p_dot*phi_s_dot + Ixz_pend*_x11*_x13*_x19*_x210*_x3 + 2*Ixz_pend*_x11*_x22*_x7*phi_s_dot*theta_s_dot + 2*Ixz_pend*_x13*_x19*theta_p_dot*theta_s_dot + Ixz_pend*_x13*_x2*_x210*_x22*_x7 + Ixz_pend*_x19*_x2*_x246*phi_s_dot*theta_s_dot + Ixz_pend*_x19*_x2*phi_s_dot*theta_s_dot + Iyy_pend*_x11*_x13*_x208*_x22 + Iyy_pend*_x11*_x19*_x7*phi_s_dot*theta_s_dot + Iyy_pend*_x11*_x19*phi_p_dot*theta_s_dot + Iyy_pend*_x11*_x2*_x22*phi_s_dot*theta_p_dot + Iyy_pend*_x13*_x19*_x2*_x210*_x7 + Iyy_pend*_x13*_x19*_x2*phi_p_dot*phi_s_dot + Iyy_pend*_x2*_x22*_x254*phi_s_dot*theta_s_dot + 2*Iyz_pend*_x11*_x13*_x2*_x202*phi_s_dot*theta_s_dot + 2*Iyz_pend*_x11*_x13*_x2*phi_s_dot*theta_s_dot + 2*Iyz_pend*_x11*_x19*_x2*_x210*_x22*_x7 + 2*Iyz_pend*_x11*_x19*_x2*_x22*phi_p_dot*phi_s_dot + Iyz_pend*_x208*_x246 + Iyz_pend*_x210*_x254*_x3 + Iyz_pend*_x284 - Iyz_pend*_x290 - Iyz_pend*_x306 + Izz_pend*_x11*_x13*_x210*_x22*_x3 + Izz_pend*_x13*_x22*theta_p_dot*theta_s_dot + Izz_pend*_x19*_x7*phi_s_dot*theta_p_dot + Izz_pend*_x19*phi_p_dot*theta_p_dot + Izz_pend*_x2*_x22*_x246*phi_s_dot*theta_s_dot - _x125*_x13*_x419 - _x140*_x202*_x305 - _x140*_x202*_x442 - _x143*_x246*_x383*phi_s_dot - _x167*_x218*_x93 - _x175*_x247 - _x176*_x247 - _x180*_x255*theta_p_dot - _x180*_x359 - _x185*_x298 - _x185*_x312 - _x19*_x414*theta_p_dot - _x201*_x255*_x453 - _x201*_x446 - _x22*_x254*_x386 - _x249*_x293*_x452 - _x253*_x445 - _x254*_x288*_x421 - _x263*_x454 - _x300*_x445 - _x300*_x448 - _x300*_x451 - _x303*_x428 - _x307*_x382 - _x317*_x387 - _x328*_x428 - _x328*_x438 - _x354*_x409 - _x354*_x412 - _x354*_x422 - _x354*_x447 - _x354*_x449 - _x383*_x93*theta_p_dot - _x425*_x454 - _x445*theta_p_dot - _x446 - _x450*theta_p_dot
    _x456 = b53*z_s_dot
    _x457 = c53*z_s
    _x458 = m_outer*z_outer
    _x459 = _x20*g
    _x460 = g*m_pend
    _x461 = _x459*m_pend
    _x462 = _x4*g
    _x463 = _x13*_x462
    _x464 = _x462*m_pend
    _x465 = _x24*_x464
    _x466 = _x13*_x46
    _x467 = _x464*_x49
    _x468 = _x366*m_pend
    _x469 = _x464*_x48
    _x470 = _x460*z_pend
    _x471 = 900*_x191/(pi**2*k_n**2)
    _x472 = _x471/eta_gear
    _x473 = n_gen_theta_p/(R_load_theta_p + R_t)
    _x474 = _x472*_x473
    _x475 = c_visc_theta_p*theta_p_dot + tau_c_theta_p*smooth_sign(theta_p_dot, friction_width)
    _x476 = _x31*m_outer
    _x477 = n_gen_phi_p/(R_load_phi_p + R_t)
    _x478 = _x472*_x477
    _x479 = c_visc_phi_p*phi_p_dot + tau_c_phi_p*smooth_sign(phi_p_dot, friction_width)
    _x480 = (1/2)*I55
    _x481 = (1/2)*_x210
    _x482 = (1/2)*theta_s_dot
    _x483 = (1/2)*_x249
    _x484 = (1/2)*_x256
    _x485 = z_s_dot**2
    _x486 = (1/2)*m_ship
    _x487 = _x253 + _x300
    _x488 = _x14*z_s_dot + _x272 - theta_s_dot*x_pp
    _x489 = _x347 + _x349 - theta_s_dot*z_pp
    _x490 = _x279 + _x40*phi_s_dot - _x41*phi_s_dot
    _x491 = (1/2)*m_outer
    _x492 = (1/2)*m_pend
    _x493 = _x22*_x255
    _x494 = -_x0*_x11*z_s_dot - _x11*_x2*phi_s_dot*x_pp - _x13*_x4*_x7*z_s_dot - _x13*_x7*phi_s_dot*y_pp + _x251 + _x53*phi_s_dot
    _x495 = (1/2)*_x204
    _x496 = (1/2)*theta_s
    _x497 = _x12*g
    _x498 = _x17*_x460
    _x499 = _x474 + c_pto_theta_p
    _x500 = _x284*_x499
    _x501 = _x284*_x471
    _x502 = _x473*_x501
    _x503 = R_t**2
    _x504 = 2*R_t
    _x505 = R_load_theta_p*_x501*n_gen_theta_p/(R_load_theta_p**2 + R_load_theta_p*_x504 + _x503)
    _x506 = _x475*theta_p_dot
    _x507 = _x478 + c_pto_phi_p
    _x508 = _x241*_x507
    _x509 = _x241*_x471
    _x510 = _x477*_x509
    _x511 = R_load_phi_p*_x509*n_gen_phi_p/(R_load_phi_p**2 + R_load_phi_p*_x504 + _x503)
    _x512 = _x479*phi_p_dot
    _x513 = 1/m_ship
    _x514 = _x513*m_pend
    _x515 = _x514*x_pend
    _x516 = _x368*_x513
    _x517 = _x49*_x514
    _x518 = _x514*z_pend
    _x519 = _x518*_x8
    _x520 = _x3*_x518
    _x521 = _x513*m_outer
    _x522 = _x31*_x521*_x75
    _x523 = _x135*_x516
    _x524 = _x44*_x514*_x75
    _x525 = _x48*_x514
    _x526 = _x11*_x138*_x525
    _x527 = _x135*_x514*_x61
    _x528 = _x365*_x513
    _x529 = _x369*_x513
    _x530 = _x1*_x529
    _x531 = _x458*_x513
    _x532 = _x13*_x531
    _x533 = _x13*_x514
    _x534 = _x533*_x60
    _x535 = _x111*_x533
    _x536 = _x525*_x7
    _x537 = _x3*_x521
    _x538 = _x13*_x529
    _x539 = _x24*_x525
    _x540 = _x517*_x63
    _x541 = _x3*_x514
    _x542 = _x19*_x99
    _x543 = _x22*_x62
    _x544 = _x1*_x8
    _x545 = _x521*_x84
    _x546 = _x521*_x85
    _x547 = _x514*_x542
    _x548 = _x514*_x543
    _x549 = (1/2)*a35
    _x550 = theta_s_ddot*z_s_dot
    _x551 = theta_s_dot*z_s_ddot
    _x552 = (1/2)*a53
    _x553 = _x203*z_s_dot + _x208*b55 + _x210*b44 + _x456*theta_s_dot + _x457*_x482 - _x482*c35*z_s + _x485*b33 + _x495*z_s_dot - _x496*c53*z_s_dot + _x549*_x550 - _x549*_x551 - _x550*_x552 + _x551*_x552
    _x554 = a33 + m_ship
    _x555 = I44*_x486
    _x556 = (1/2)*Ixx_outer
    _x557 = _x556*m_outer
    _x558 = _x556*m_pend
    _x559 = (1/2)*Ixx_pend
    _x560 = _x559*m_outer
    _x561 = _x559*m_pend
    _x562 = I44*_x491
    _x563 = I44*_x492
    _x564 = _x556*m_ship
    _x565 = _x559*m_ship
    _x566 = x_outer**2
    _x567 = m_outer*m_ship
    _x568 = x_pp**2
    _x569 = m_pend*m_ship
    _x570 = m_outer*m_pend
    _x571 = 2*x_outer
    _x572 = 2*_x569
    _x573 = I66*_x491
    _x574 = I66*_x492
    _x575 = (1/2)*Izz_outer
    _x576 = _x575*m_ship
    _x577 = (1/2)*Izz_pend
    _x578 = _x577*m_ship
    _x579 = I66*_x486
    _x580 = _x575*m_outer
    _x581 = _x575*m_pend
    _x582 = _x577*m_outer
    _x583 = _x577*m_pend
    _x584 = _x573 + _x574 + _x576 + _x578 - _x579 - _x580 - _x581 - _x582 - _x583
    _x585 = _x480*m_outer
    _x586 = _x480*m_pend
    _x587 = (1/2)*Iyy_outer
    _x588 = _x587*m_ship
    _x589 = (1/2)*Iyy_pend
    _x590 = _x589*m_ship
    _x591 = _x480*m_ship
    _x592 = _x587*m_outer
    _x593 = _x587*m_pend
    _x594 = _x589*m_outer
    _x595 = _x589*m_pend
    _x596 = _x585 + _x586 + _x588 + _x590 - _x591 - _x592 - _x593 - _x594 - _x595
    _x597 = y_pp**2
    _x598 = 2*y_outer
    _x599 = -_x555 - _x557 - _x558 - _x560 - _x561 + _x562 + _x563 + _x564 + _x565
    _x600 = z_pp**2
    _x601 = 2*z_outer
    _x602 = -_x559 + _x577 + _x589
    _x603 = _x559 + _x577 - _x589
    _x604 = _x559 - _x577 + _x589
    _x605 = Ixy_pend**2
    _x606 = Iyz_pend**2
    _x607 = Ixz_pend**2
    _x608 = Iyy_pend**2
    _x609 = Izz_pend**2
    _x610 = Ixx_pend**2
    _x611 = -_x556 + _x575 + _x587
    _x612 = _x556 + _x575 - _x587
    _x613 = _x556 - _x575 + _x587
    _x614 = Ixy_outer**2
    _x615 = Iyz_outer**2
    _x616 = Ixz_outer**2
    _x617 = Iyy_outer**2
    _x618 = Izz_outer**2
    _x619 = Ixx_outer**2
    return {
        "mass_matrix": [
            [-_x10*m_outer - _x10*m_pend + _x10*m_ship + a33 + m_outer*(_x16 + _x18**2 + _x6) + m_pend*(_x16 + _x27**2 + _x30**2), _x83, _x109 + a35, _x110, _x115],
            [_x83, _x116 + _x117 + _x128*_x7 + _x135*(_x122 + _x133 + _x134) + _x146*(_x121*_x81 + _x147 + _x148 - _x149 + _x150) + _x151*(_x125*_x81 + _x152 + _x154 - _x155 + _x156) + _x2*(-_x122 - _x123) + _x2*(-_x124 - _x125) + _x7*(-_x118 - _x119) + _x7*(-_x120 - _x121) + _x75*(_x129 + _x130 + _x132) + _x75*(_x136 + _x137 - _x139 + _x141 + _x144) + a44 - m_outer*(_x33**2 + _x36**2 + _x43**2) + m_outer*(_x52**2 + _x54**2 + _x59**2) - m_pend*(_x45**2 + _x47**2 + _x50**2) + m_pend*(_x65**2 + _x73**2 + _x82**2), _x178, _x179, _x187],
            [_x109 + a53, _x178, -Iyy_outer - Iyy_pend - _x102*_x173 + _x11*_x163 + _x11*_x169 - _x13*_x166 - _x177*_x93 - _x188 + a55 - m_outer*(_x105**2 + _x106**2) + m_outer*(_x86**2 + _x89**2 + _x92**2) - m_pend*(_x107**2 + _x108**2) + m_pend*(_x104**2 + _x94**2 + _x98**2), _x189, _x190],
            [_x110, _x179, _x189, Iyy_pend + _x193 + m_pend*(_x194 + _x195), _x196],
            [_x115, _x187, _x190, _x196, Ixx_outer + _x181*_x22 - _x183*_x19 + _x197 + m_outer*(_x198 + _x199) + m_pend*(_x112**2 + _x200*_x201 + _x200*_x202)],
        ],
        "forcing":
        [
            F3 + _x0*_x207*m_ship - _x203 - _x204 - b33*z_s_dot - c33*z_s + m_outer*(_x0*_x231 + _x14*_x216 - _x20*_x223) - m_outer*(_x15*_x271 + _x18*_x259 - _x20*_x283) + m_pend*(_x0*_x240 + _x14*_x234 - _x20*_x237) - m_pend*(_x15*_x364 + _x27*_x341 + _x30*_x318),  # z_s
            F4 + _x0*_x11*_x19*_x7*g*m_pend*x_pend + _x0*_x11*_x22*_x7*g*m_pend*z_pend + _x0*_x11*_x7*g*m_outer*z_outer + _x0*_x13*_x7*g*m_outer*y_outer + _x0*_x13*_x7*g*m_pend*y_pend + _x0*_x19*_x2*g*m_pend*z_pend + _x0*_x2*g*m_pend*x_pend + _x13*_x19*_x4*g*m_pend*x_pend + _x13*_x22*_x4*g*m_pend*z_pend + _x13*_x4*g*m_outer*z_outer - _x135*_x399 - _x146*_x455 - _x151*_x444 - _x2*(-I44*_x371 + I55*_x371 + I66*_x371) - _x2*(Ixx_outer*_x7*phi_s_dot*theta_s_dot + Ixy_outer*_x208 + 2*Ixz_outer*_x2*phi_s_dot*theta_s_dot - Izz_outer*_x371 - _x131*_x337 - _x249*_x374 - _x388) - _x2*(Ixx_pend*_x7*phi_s_dot*theta_s_dot + Ixy_pend*_x208 - Ixy_pend*_x211 + 2*Ixz_pend*_x2*phi_s_dot*theta_s_dot - Izz_pend*_x371 - _x153*_x337 - _x249*_x383) - _x22*_x370*_x48 - _x365*_x366 - _x366*_x369 - _x367*_x368 - _x370*_x49 - _x392*_x7 + _x4*g*m_outer*y_outer + _x4*g*m_pend*y_pend - _x406*_x75 - _x427*_x75 - _x7*(-I44*_x359 - I55*_x359 + I66*_x2*phi_s_dot*theta_s_dot) - _x7*(Ixx_pend*_x359 + _x157*_x381 + _x256*_x383 - _x377*_x384 - _x382 - _x386 + _x387) - _x7*(_x129*_x381 - _x372 + _x373 + _x375 - _x376*_x377 - _x379 + _x380) - b44*phi_s_dot - c44*phi_s + m_outer*(_x216*_x33 + _x223*_x36 + _x231*_x43) - m_outer*(_x259*_x59 + _x271*_x54 + _x283*_x52) + m_pend*(_x234*_x45 + _x237*_x47 + _x240*_x50) - m_pend*(_x318*_x82 + _x341*_x73 + _x364*_x65),  # phi_s
            F5 - I44*_x442 + I66*_x442 + Ixz_outer*_x218 + _x102*_x455 - _x11*_x406 - _x11*_x427 + _x118*_x381 + _x120*_x381 - _x123*_x337 + _x13*_x399 - _x14*_x460*x_pend - _x19*_x467 + _x19*_x468*_x48 + _x29*_x460*_x62 + _x34*_x463*m_outer - _x404 - _x416 - _x423 + _x424 + _x444*_x93 - _x456 - _x457 - _x458*_x459 + _x459*_x85*m_outer - _x461*z_pend + _x464*_x466 + _x465*x_pend - b55*theta_s_dot - c55*theta_s + m_outer*(_x105*_x223 + _x106*_x216) - m_outer*(_x259*_x92 + _x271*_x89 + _x283*_x86) + m_pend*(_x107*_x237 + _x108*_x234) - m_pend*(_x104*_x341 + _x318*_x98 + _x364*_x94),  # theta_s
            _x0*_x13*_x22*g*m_pend*x_pend + _x11*_x19*_x4*_x7*g*m_pend*z_pend - _x111*_x461 - _x19*_x469 - _x28*_x470 - _x426 - _x465*_x99 - _x474*theta_p_dot - _x475 - c_pto_theta_p*theta_p_dot - m_pend*(-_x318*z_pend + _x341*x_pend),  # theta_p
            _x0*_x11*_x19*g*m_pend*x_pend + _x0*_x11*_x22*g*m_pend*z_pend + _x0*_x11*g*m_outer*z_outer + _x0*_x13*g*m_outer*y_outer + _x0*_x13*g*m_pend*y_pend + _x13*_x19*_x4*_x7*g*m_pend*x_pend + _x13*_x22*_x4*_x7*g*m_pend*z_pend + _x13*_x4*_x7*g*m_outer*z_outer + _x19*_x444 - _x22*_x455 - _x366*_x476 - _x392 - _x44*_x468 - _x478*phi_p_dot - _x479 - c_pto_phi_p*phi_p_dot - m_outer*(_x259*y_outer - _x271*z_outer) - m_pend*(_x112*_x364 + _x113*_x341 + _x114*_x318),  # phi_p
        ],
        "kinetic_energy": _x116*_x481 + _x117*_x481 + (1/2)*_x193*_x284 + (1/2)*_x197*_x241 + _x208*_x480 + (1/2)*_x208*a55 + (1/2)*_x210*a44 + (1/2)*_x276*a35 + (1/2)*_x276*a53 + _x482*(-_x383 - _x415 - _x453) + _x482*(-_x131*phi_s_dot - _x374 - _x389) + _x483*(-_x394 - _x397 - _x400) + _x483*(-Ixy_pend*theta_s_dot - _x414 - _x421) + _x484*(-Iyz_outer*theta_s_dot - _x376 - _x378) + _x484*(-Iyz_pend*theta_s_dot - _x384 - _x385) + (1/2)*_x485*a33 + _x486*(_x1*_x485 + _x485*_x6 + _x485*_x9) + (1/2)*_x487*(Ixy_outer*phi_p_dot + _x130*phi_s_dot + _x132*phi_s_dot + _x161*theta_s_dot + _x389 - _x396) - _x491*((-_x242 - _x489 + theta_s_dot*z_outer)**2 + (-_x244 + _x37*phi_s_dot + _x490)**2 + (_x261 + _x488 - theta_s_dot*x_outer)**2) + _x491*((_x11*_x2*phi_s_dot*x_outer - _x244 - _x248 - _x274 - _x494)**2 + (_x252 - _x347 - _x349 - _x51*phi_s_dot + _x75*phi_s_dot*z_outer + _x84*theta_s_dot + _x85*theta_s_dot)**2 + (_x261 - _x342 - _x345 - _x346 + _x355 + _x357 + _x361 - _x57*phi_s_dot - _x90*theta_s_dot + phi_p_dot*y_outer)**2) - _x492*((-_x287 - _x489 + theta_s_dot*z_pend)**2 + (-_x294 + _x319 + _x490)**2 + (_x350 + _x488 - theta_s_dot*x_pend)**2) + _x492*((_x11*_x2*_x22*phi_s_dot*x_pend - _x111*phi_p_dot + _x13*_x19*theta_s_dot*z_pend - _x249*_x60 - _x331 - _x336 - _x493*x_pend - _x494 - _x61*phi_s_dot)**2 + (-_x100*theta_s_dot - _x101*theta_s_dot - _x114*_x255 + _x21*z_s_dot - _x23*z_s_dot + _x26*z_s_dot + _x287*_x69 + _x296*y_pend - _x299 + _x343 + _x66*phi_s_dot + _x67*phi_s_dot + _x70*phi_s_dot + _x71*phi_s_dot - _x72*phi_s_dot - _x99*theta_s_dot)**2 + (_x113*_x255 + _x138*_x25*z_s_dot - _x28*z_s_dot - _x287*_x81 - _x29*z_s_dot + _x329 + _x62*theta_s_dot + _x74*phi_s_dot + _x76*phi_s_dot - _x77*phi_s_dot + _x78*phi_s_dot + _x79*phi_s_dot - _x80*phi_s_dot + _x95*theta_s_dot - _x97*theta_s_dot - theta_p_dot*z_pend)**2) + (1/2)*(_x249 + phi_p_dot)*(_x126*phi_s_dot + _x127*phi_s_dot + _x158*theta_s_dot - _x159*theta_s_dot + _x393 + _x397) + (1/2)*(-_x255 + _x413)*(Ixz_outer*phi_p_dot - _x165*theta_s_dot + _x376 + _x390 + _x402 + _x403) + (1/2)*(_x487 - theta_p_dot)*(-Ixy_pend*_x315 - Iyz_pend*_x493 + _x137*phi_s_dot - _x139*phi_s_dot + _x141*phi_s_dot + _x167*theta_s_dot + _x184*phi_p_dot - _x428 - _x440 + _x441 + _x443) + (1/2)*(_x145*phi_s_dot + _x296 + _x311 - _x315)*(-Ixy_pend*theta_p_dot + _x150*phi_s_dot + _x408 + _x410 + _x411 + _x421*_x81 - _x431 + _x432 - _x433 - _x435 - _x436) + (1/2)*(_x11*_x2*_x22*phi_s_dot - _x303 - _x328 - _x493)*(-Iyz_pend*theta_p_dot - Izz_pend*_x493 - _x174*_x255 + _x409 + _x412 + _x422 + _x447 - _x448 + _x449 + _x450 - _x451),
        "potential_energy": -_x111*_x498 + _x138*_x464*_x99 - _x17*_x458*g + _x21*_x470 - _x22*_x469 - _x365*_x367 + _x365*_x497 + _x366*_x368 - _x367*_x369 - _x368*_x462 + _x369*_x497 + _x44*_x463*m_pend + _x457*_x496 + _x463*_x476 - _x467 + _x468*_x61 + _x469 + _x495*z_s - _x498*_x60 + (1/2)*c33*z_s**2 + (1/2)*c44*phi_s**2 + (1/2)*c55*theta_s**2,
        "outputs":
        [
            -_x499*theta_p_dot,  # tau_pto_theta_p
            _x500,  # P_pto_theta_p
            _x502,  # P_elec_theta_p
            _x505,  # P_load_theta_p
            _x506,  # P_friction_theta_p
            -_x507*phi_p_dot,  # tau_pto_phi_p
            _x508,  # P_pto_phi_p
            _x510,  # P_elec_phi_p
            _x511,  # P_load_phi_p
            _x512,  # P_friction_phi_p
            _x500 + _x508,  # P_pto
            _x502 + _x510,  # P_elec
            _x505 + _x511,  # P_load
            _x506 + _x512,  # P_friction
            _x146*x_pend + _x151*z_pend + _x2*z_pp + _x466 + _x7*x_pp,  # cg_x
            _x0*_x40 - _x0*_x41 + _x4*y_pp + x_pend*(_x0*_x2*_x22 - _x102*_x4 - _x12*_x138) + y_pend*(_x11*_x4 - _x17*_x7) + z_pend*(-_x0*_x19*_x2 - _x12*_x24 - _x4*_x93),  # cg_y
            _x0*y_pp + _x15*y_pend + _x27*z_pend + _x30*x_pend - _x4*_x40 + _x4*_x41 + z_s,  # cg_z
            -_x1*_x19*_x520 + _x1*_x2*_x513*_x7*m_outer*z_outer + _x1*_x2*_x513*_x7*m_pend*z_pend + _x1*_x22*_x3*_x513*m_pend*x_pend - _x1*_x3*_x515 - _x1*_x522 - _x1*_x523 - _x1*_x524 - _x1*_x526 - _x1*_x527 + _x11*_x19*_x2*_x513*_x7*m_pend*x_pend + _x11*_x2*_x22*_x513*_x7*m_pend*z_pend + _x11*_x2*_x513*_x7*m_outer*z_outer + _x13*_x2*_x513*_x7*m_outer*y_outer + _x13*_x2*_x513*_x7*m_pend*y_pend - _x19*_x518*_x6 - _x19*_x519 + _x2*_x5*_x513*_x7*m_outer*z_outer + _x2*_x5*_x513*_x7*m_pend*z_pend - _x2*_x516 - _x2*_x517 + _x22*_x3*_x5*_x513*m_pend*x_pend + _x22*_x513*_x8*m_pend*x_pend - _x5*_x522 - _x5*_x523 - _x5*_x524 - _x5*_x526 - _x5*_x527 - _x515*_x6 - _x515*_x8,  # cg_shift_x
            _x1*_x11*_x513*m_outer*y_outer + _x1*_x11*_x513*m_pend*y_pend - _x1*_x528 - _x1*_x532 - _x1*_x534 - _x1*_x535 + _x11*_x5*_x513*m_outer*y_outer + _x11*_x5*_x513*m_pend*y_pend - _x5*_x528 - _x5*_x529 - _x5*_x532 - _x5*_x534 - _x5*_x535 - _x530,  # cg_shift_y
            -_x1*_x519 + _x1*_x536 - _x1*_x539 + _x1*_x540 + _x13*_x530*_x8 - _x3*_x531 + _x3*_x538 + _x5*_x536 - _x5*_x539 + _x5*_x540 - _x518*_x9 - _x520 - _x531*_x544 - _x531*_x9 - _x536 + _x537*_x84 + _x537*_x85 + _x538*_x9 + _x539 - _x540 + _x541*_x542 + _x541*_x543 + _x544*_x545 + _x544*_x546 + _x544*_x547 + _x544*_x548 + _x545*_x9 + _x546*_x9 + _x547*_x9 + _x548*_x9,  # cg_shift_z
            F3*z_s_dot + F4*phi_s_dot + F5*theta_s_dot,  # P_wave
            _x553,  # P_hull
            F3*z_s_dot + F4*phi_s_dot + F5*theta_s_dot - _x553,  # P_base
        ],
        "constraints":
        [
            _x554,
            I44 + a44,
            _x554*(I55 + a55) - (_x549 + _x552)**2,
            I44 + I55 - I66,
            -I44 + I55 + I66,
            I44 + I66 + _x188,
            -m_outer - m_pend + m_ship,
            -_x194*_x569 + _x194*m_outer*m_pend - _x555 - _x557 - _x558 - _x560 - _x561 + _x562 + _x563 + _x564 + _x565 - _x566*_x567 + _x566*m_outer*m_pend - _x567*_x568 - _x567*_x571*x_pp - _x568*_x569 - _x570*_x571*x_pend - _x572*x_pend*x_pp - _x584 - _x596,
            -_x198*_x567 + _x198*m_outer*m_pend - _x200*_x569 + _x200*m_outer*m_pend - _x567*_x597 - _x567*_x598*y_pp - _x569*_x597 - _x570*_x598*y_pend - _x572*y_pend*y_pp - _x584 + _x585 + _x586 + _x588 + _x590 - _x591 - _x592 - _x593 - _x594 - _x595 - _x599,
            -_x195*_x569 + _x195*m_outer*m_pend - _x199*_x567 + _x199*m_outer*m_pend - _x567*_x600 - _x567*_x601*z_pp - _x569*_x600 - _x570*_x601*z_pend - _x572*z_pend*z_pp + _x573 + _x574 + _x576 + _x578 - _x579 - _x580 - _x581 - _x582 - _x583 - _x596 - _x599,
            _x602,
            _x603,
            _x604,
            _x602*_x603 - _x605,
            _x603*_x604 - _x606,
            _x602*_x604 - _x607,
            -1/8*Ixx_pend**3 - 1/4*Ixx_pend*Iyy_pend*Izz_pend + (1/2)*Ixx_pend*_x606 + (1/8)*Ixx_pend*_x608 + (1/8)*Ixx_pend*_x609 - Ixy_pend*Ixz_pend*_x452 - 1/8*Iyy_pend**3 + (1/2)*Iyy_pend*_x607 + (1/8)*Iyy_pend*_x609 + (1/8)*Iyy_pend*_x610 - 1/8*Izz_pend**3 + (1/2)*Izz_pend*_x605 + (1/8)*Izz_pend*_x608 + (1/8)*Izz_pend*_x610 - _x559*_x605 - _x559*_x607 - _x577*_x606 - _x577*_x607 - _x589*_x605 - _x589*_x606,
            _x611,
            _x612,
            _x613,
            _x611*_x612 - _x614,
            _x612*_x613 - _x615,
            _x611*_x613 - _x616,
            -1/8*Ixx_outer**3 - 1/4*Ixx_outer*Iyy_outer*Izz_outer + (1/2)*Ixx_outer*_x615 + (1/8)*Ixx_outer*_x617 + (1/8)*Ixx_outer*_x618 - 2*Ixy_outer*Ixz_outer*Iyz_outer - 1/8*Iyy_outer**3 + (1/2)*Iyy_outer*_x616 + (1/8)*Iyy_outer*_x618 + (1/8)*Iyy_outer*_x619 - 1/8*Izz_outer**3 + (1/2)*Izz_outer*_x614 + (1/8)*Izz_outer*_x617 + (1/8)*Izz_outer*_x619 - _x556*_x614 - _x556*_x616 - _x575*_x615 - _x575*_x616 - _x587*_x614 - _x587*_x615,
        ],
        "singularities":
        [],
    }
