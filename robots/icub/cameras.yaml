# Eye cameras of robots/icub (periskin camera description, version 1).
#
# One entry per camera under `cameras:`, keyed by its name (the camera plugin's `left` /
# `right`). Fields:
#   frame        URDF frame the camera is fixed to (here the eye links, which are iKin's eye
#                frames getH(7)).
#   xyz, rpy     pose X_FC of the camera optical frame C in that frame F [m, rad; URDF rpy
#                convention R = Rz(yaw) Ry(pitch) Rx(roll)]. Identity here: l_eye / r_eye
#                already are optical frames.
#   width, height  image size [pixels].
#   fx, fy, cx, cy  pinhole intrinsics [pixels]: a point p_CP = (x, y, z), z > 0, projects to
#                u = fx x / z + cx, v = fy y / z + cy, where (u, v) are continuous image
#                coordinates with (0, 0) at the top-left corner of the top-left pixel, so
#                pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5);
#                cx = width / 2, cy = height / 2 is the exact image centre.
#   distortion   Brown-Conrady [k1, k2, p1, p2, k3] (zeros: an ideal pinhole).
#   near_clip, far_clip  rendering depth range [m] along +z. near_clip (0.02 m) is larger
#                than the eyeball radius (0.014 m) so a camera never renders its own eye.
#   rate_hz      default frame rate.
#
# Optical frame convention: +z forward along the optical axis, +x to the right of the image,
# +y down the image. At q = 0 the eyes look forward (-x of root_link), +x of the camera is
# the robot's right (+y of root_link), +y is down (-z of root_link).
#
# Values: iCub_SIM defaults (icub-main app/cameraCalibration/conf/icubSimEyes.ini): 320x240,
# fx = fy = 257.34 (vertical field of view 50 deg), cx = 160, cy = 120, no distortion. The
# Gazebo models use fx = fy = 343.12 (horizontal field of view 50 deg); real robots are
# calibrated per eye (e.g. fx ~ 220-226, k1 ~ -0.37): override in the world file.
# Stereo baseline: 0.068 m (eye centres at -/+0.034 m along the tilt axis).
version: 1
convention: optical  # +z forward, +x right, +y down
cameras:
  left:
    frame: l_eye
    xyz: [0, 0, 0]
    rpy: [0, 0, 0]
    width: 320
    height: 240
    fx: 257.34
    fy: 257.34
    cx: 160.0
    cy: 120.0
    distortion: [0, 0, 0, 0, 0]
    near_clip: 0.02
    far_clip: 20.0
    rate_hz: 30
  right:
    frame: r_eye
    xyz: [0, 0, 0]
    rpy: [0, 0, 0]
    width: 320
    height: 240
    fx: 257.34
    fy: 257.34
    cx: 160.0
    cy: 120.0
    distortion: [0, 0, 0, 0, 0]
    near_clip: 0.02
    far_clip: 20.0
    rate_hz: 30
