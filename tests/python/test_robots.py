"""tfservo.Robot: the camera Jacobian against central differences of the
camera pose, the singularity gradient against differences of the measure,
the limits against the files that give them."""

import os
import xml.etree.ElementTree

import numpy
import pytest

import tfservo

ROBOTS = [None, "robot/ur5e_point.ini", "robot/panda_point.ini", "robot/iiwa14_point.ini",
          "robot/viper850_point.ini"]


def twist_of(fMc_a, fMc_b, h):
    """The camera twist (v, omega) in the camera frame that takes pose a to pose b in time 2h."""
    R = fMc_a[:3, :3]
    dR = fMc_a[:3, :3].T @ fMc_b[:3, :3]
    omega = numpy.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]]) / 2
    v = R.T @ (fMc_b[:3, 3] - fMc_a[:3, 3])
    return numpy.concatenate([v, omega]) / (2 * h)


@pytest.mark.parametrize("ini", ROBOTS, ids=["afma6", "ur5e", "panda", "iiwa14", "viper850"])
def test_jacobian_and_singularity_gradient_by_central_differences(ini):
    robot = tfservo.Robot(ini)
    rng = numpy.random.default_rng(11)
    span = robot.q_max - robot.q_min
    h = 1e-6
    for _ in range(5):
        q = robot.q_min + span * rng.uniform(0.2, 0.8, robot.joints)
        k = robot.kinematics(q, measure="manipulability")
        assert k.fMc.shape == (4, 4) and k.J.shape == (6, robot.joints)
        for j in range(robot.joints):
            dq = numpy.zeros(robot.joints)
            dq[j] = h
            a = robot.kinematics(q - dq, measure="manipulability")
            b = robot.kinematics(q + dq, measure="manipulability")
            numeric = twist_of(a.fMc, b.fMc, h)
            assert numpy.abs(numeric - k.J[:, j]).max() < 1e-6, (ini, j)
            slope = (b.singularity - a.singularity) / (2 * h)
            assert abs(slope - k.gradient[j]) < 1e-5 * max(1.0, abs(slope)), (ini, j)
        w = numpy.sqrt(numpy.linalg.det(k.J @ k.J.T))
        assert k.singularity == pytest.approx(w, rel=1e-9)


def test_the_gantry_is_the_paper_robot():
    robot = tfservo.Robot()
    assert (robot.model, robot.joints) == ("afma6", 6)
    d = numpy.pi / 180
    assert robot.q_min.tolist() == pytest.approx([-0.740, -0.750, -0.496, -171 * d, -5 * d, -90 * d])
    assert robot.q_max.tolist() == pytest.approx([0.750, 0.640, 0.500, 162 * d, 141 * d, 90 * d])
    assert robot.prismatic == [True, True, True, False, False, False]
    k = robot.kinematics(robot.q_init)
    assert k.det_J == pytest.approx(numpy.linalg.det(k.J), rel=1e-9)
    assert robot.default_measure == "det"


def test_an_arm_has_its_urdf_limits():
    robot = tfservo.Robot("robot/ur5e_point.ini")
    assert (robot.model, robot.joints) == ("urdf", 6)
    assert robot.prismatic == [False] * 6
    assert (robot.q_min < robot.q_max).all()
    # Its URDF's <limit>s, joint by joint, as the file writes them.
    tree = xml.etree.ElementTree.parse(os.path.join(tfservo.share_dir, "robots", "ur5e.urdf"))
    limits = [j.find("limit") for j in tree.getroot().iter("joint") if j.get("type") in ("revolute", "prismatic")]
    assert robot.q_min.tolist() == [float(l.get("lower")) for l in limits]
    assert robot.q_max.tolist() == [float(l.get("upper")) for l in limits]
    assert robot.dq_max.tolist() == [float(l.get("velocity")) for l in limits]
    seven = tfservo.Robot("robot/panda_point.ini")
    assert seven.joints == 7 and seven.default_measure == "manipulability"
    with pytest.raises(ValueError, match="det needs 6 joints"):
        seven.kinematics(seven.q_init, measure="det")


def test_bad_input():
    robot = tfservo.Robot()
    with pytest.raises(ValueError, match=r"q: expected shape \(6,\), got \(5,\)"):
        robot.kinematics(numpy.zeros(5))
    with pytest.raises(ValueError, match="finite"):
        robot.kinematics(numpy.full(6, numpy.nan))
    with pytest.raises(tfservo.ConfigError) as e:
        tfservo.Robot(set={"robot.urdf_file": "missing.urdf", "robot.model": "urdf"})
    assert e.value.section == "robot"


@pytest.mark.parametrize("ini", ROBOTS[:2], ids=["afma6", "ur5e"])
def test_big_endian_joints_give_the_same_kinematics(ini):
    # Before: '>f8' bytes were read as native doubles, the kinematics of other joints.
    robot = tfservo.Robot(ini)
    q = robot.q_min + (robot.q_max - robot.q_min) * numpy.linspace(0.2, 0.7, robot.joints)
    native, swapped = robot.kinematics(q), robot.kinematics(q.astype(">f8"))
    for name in ("fMc", "J", "gradient"):
        assert getattr(swapped, name).tolist() == getattr(native, name).tolist(), name
    assert swapped.singularity == native.singularity
