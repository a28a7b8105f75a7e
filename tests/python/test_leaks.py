"""No leak: 10^5 controller steps and 200 runs from Python leave the
process's resident memory within 5 MB of where it was after a warm-up."""

import numpy

import tfservo


def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    raise AssertionError("no VmRSS in /proc/self/status")


def test_controller_steps_do_not_leak():
    robot = tfservo.Robot()
    k = robot.kinematics(robot.q_init)
    c = tfservo.Controller(6, robot.q_min, robot.q_max, settings={"secondary": "thresholds"})
    c.reset(robot.q_init)
    features, desired = numpy.array([0.1, 0.05]), numpy.zeros(2)

    def steps(n):
        for _ in range(n):
            qdot, report = c.step(features, desired, k.J, robot.q_init)
            report.error, report.projector

    steps(10000)
    before = rss_mb()
    steps(100000)
    assert rss_mb() - before < 5.0


def test_runs_do_not_leak():
    def runs(n):
        for _ in range(n):
            r = tfservo.run("paper/table1_thresholds.ini", set={"features.source": "projection"})
            assert r.status == "converged"

    runs(20)
    before = rss_mb()
    runs(200)
    assert rss_mb() - before < 5.0
