# Scalar design values stated in the thesis text (inputs, not results).
# Each entry: value (as printed), unit (see mbotlib/units.py), source (section, page), and an optional note.
ready_pose:
  value: [15, 30, 0, 120, 0, 60]
  unit: deg
  source: "§2.7, p. 20"
  note: "Chosen from the singularity analysis. q4 = 120 deg lies outside the first-octant bounds of §6.1.2."
first_octant_lower:
  value: [0, 0, 0, 0, 0, 0]
  unit: rad
  source: "§6.1.2, p. 55"
first_octant_upper:
  value: [1.5707963267948966, 0.7853981633974483, 0.7853981633974483, 1.5707963267948966, 1.5707963267948966, 1.5707963267948966]
  unit: rad
  source: "§6.1.2, p. 55"
  note: "Printed as [pi/2, pi/4, pi/4, pi/2, pi/2, pi/2]."
payload_mass:
  value: 30
  unit: g
  source: "§2.8.5, p. 23"
  note: "The surgical micro-drill, fixed maximum mass."
workspace_envelope:
  value: [40, 40, 30]
  unit: mm
  source: "§2.1, p. 10"
  note: "Maximum envelope the end effector must manoeuvre in."
placement_tolerance:
  value: 0.3
  unit: mm
  source: "§1.1, p. 2"
  note: "Deviation within which an ideally positioned cochleostomy must be placed [2, 3]."
cochleostomy_diameter:
  value: [0.5, 1.0]
  unit: mm
  source: "§1.1, p. 2"
mastoid_cavity_depth:
  value: 35
  unit: mm
  source: "§1.1, p. 1"
facial_recess_width:
  value: 2
  unit: mm
  source: "§1.1, p. 2"
  note: "Separation of the facial nerve and the chorda tympani at the facial recess."
burr_clearance:
  value: 1
  unit: mm
  source: "§1.1, p. 2"
  note: "The drill burr passes within less than 1 mm of critical structures."
drill_speed:
  value: [1, 2]
  unit: rad/s
  source: "§2.1, p. 10"
  note: "Speculated speed of the circular clearing motion."
tool_rotation_x:
  value: 90
  unit: deg
  source: "§2.2, p. 11; §2.4, p. 14"
  note: "The tool transform is a rotation R_x(90 deg) of the last link."
base_mount_rotation_x:
  value: 180
  unit: deg
  source: "Abstract; §1.3, p. 7; §2.1, p. 10"
  note: "The arm hangs from the surgical microscope boom and 'operates in inverted +z-axis': the base z axis points down, so the base is an upright world frame turned by R_x(180 deg). The mount's height and its turn about the vertical are not published (zero in mbot.urdf)."
sample_period_inner:
  value: 800
  unit: us
  source: "Eq. (52), §4.1, p. 29"
sample_period_outer:
  value: 3.2
  unit: ms
  source: "Eq. (100), §4.2.2, p. 44"
encoder_resolution:
  value: 0.05
  unit: deg
  source: "§4.1, p. 28; Table 5.1"
max_drive_speed:
  value: 7.6
  unit: rad/s
  source: "Table 5.1, p. 50"
  note: "§4.1 says 'approximately 8 rad/s'."
max_joint_displacement:
  value: 1.5707963267948966
  unit: rad
  source: "§4.1, p. 28"
  note: "Printed as pi/2."
baud_rate:
  value: 57600
  unit: bit/s
  source: "§5.5, p. 54"
drive_supply_voltage:
  value: 5
  unit: V
  source: "§5.3, p. 52"
motor_driver_current:
  value: 0.6
  unit: A
  source: "§5.3, p. 52"
  note: "Per phase, of the solid-state motor driver IC."
circle_center:
  value: [61.8, 20.1, 17.3]
  unit: mm
  source: "§6.3, p. 57"
circle_radius:
  value: 10
  unit: mm
  source: "§6.3, p. 57"
circle_z_displacement:
  value: 10
  unit: mm
  source: "§6.3, p. 57"
circle_speed:
  value: 0.6
  unit: rad/s
  source: "§6.3, p. 57"
lspb_test_sim:
  value: [0, 0.5, 0.5]
  unit: "-"
  source: "§6.4, p. 59"
  note: "Start [rad], end [rad], duration [s] of the simulated joint-controller test."
lspb_test_hw:
  value: [1, 57]
  unit: deg
  source: "§6.4, p. 60"
  note: "Start and end of the measured joint-controller test (printed 0.0175 rad to 1 rad)."
ping_pong_ball_diameter:
  value: 40
  unit: mm
  source: "§6.5.1, p. 62"
  note: "A table-tennis ball; the diameter is the standard ball, not printed in the thesis."
mean_inertia_link2:
  value: 2.3918e-3
  unit: kg*m^2
  source: "§4.1.3, p. 34"
  note: "M22, the mean inertia of link 2 used for J_t in Eq. (87), as printed. Suspected unit slip (2.3918e5 g·mm² = 2.3918e-4 kg·m²); the claim is owned by the Chapter 2 dynamics notebook."
velocity_p_gain:
  value: 35.9
  unit: "-"
  source: "§4.2.1.1, p. 40"
  note: "The proportional velocity controller of Fig. 4.8, chosen in sisotool [V/(rad/s)]."
velocity_lag_compensator:
  value: [110, 60, 6]
  unit: "-"
  source: "Eq. (96), §4.2.1.1, p. 41"
  note: "C_1 = K (s + z) / (s + p): gain K [V/(rad/s)], zero z [rad/s], pole p [rad/s]."
position_p_gain:
  value: 112.26
  unit: "-"
  source: "Eq. (98), §4.2.1.2, p. 43"
  note: "The proportional position controller C_2 [(rad/s)/rad]."
samples_per_rise_time:
  value: 6
  unit: "-"
  source: "§4.1, p. 29"
  note: "'It is recommended to have at least 6 samples before rise time period.'"
overshoot_inner:
  value: 0.2
  unit: "-"
  source: "Eq. (56), §4.1, p. 29"
bandwidth_ratio:
  value: 4
  unit: "-"
  source: "Eq. (59), §4.1, p. 29"
  note: "Inner-to-outer loop bandwidth ratio, chosen from 4-10."
drive_supply_current:
  value: 4
  unit: A
  source: "§5.3, p. 52"
  note: "The 5 V supply of the drives is 'capable of providing 4A'."
lspb_test_hw_rad:
  value: [0.0175, 1]
  unit: rad
  source: "§6.4, p. 60"
  note: "The measured joint-controller test as printed in radians (in degrees: lspb_test_hw)."
