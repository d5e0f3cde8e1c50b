"""The motor map library on a plant written in Python: a pendulum held upright by a PD
controller that does not know a constant disturbance torque. The map, learning at
100 Hz from the paper's reward, adds the feed-forward torque that cancels the offset."""
import numpy as np

import cheetah_mmc as mmc

DT, LEARN_EVERY = 0.001, 10             # 1 kHz plant, the map learns at 100 Hz
KP, KD, DISTURBANCE = 20.0, 2.0, 3.0    # N m/rad, N m s/rad, N m (unknown to the PD)


def run(seconds, map_=None, learn=True):
    """Simulates; returns the mean |angle| over the last 2 s, deg."""
    theta, omega, u_map, errors = 0.0, 0.0, np.zeros(1), []
    for k in range(int(seconds / DT)):
        e_deg, edot_deg = np.degrees(theta), np.degrees(omega)
        if map_ is not None and k % LEARN_EVERY == 0:
            x = np.array([e_deg, edot_deg])
            u_map = map_.learn(x, mmc.paper_reward(e_deg, edot_deg)) if learn else map_.lookup(x)
        torque = -KP * theta - KD * omega + DISTURBANCE + u_map[0]
        omega += DT * (torque + 9.81 * np.sin(theta))   # unit mass and length
        theta += DT * omega
        errors.append(abs(e_deg))
    return float(np.mean(errors[-int(2.0 / DT):]))


if __name__ == "__main__":
    motor_map = mmc.MotorMap(rows=10, cols=10, n_in=2, n_out=1, alpha=[0.5], epochs=300,
                             iterations_per_epoch=10, input_init_lo=[-2.0, -5.0],
                             input_init_hi=[2.0, 5.0], seed=1)
    before = run(10.0)
    for _ in range(6):
        run(5.0, motor_map)
    motor_map.mode = "deploy"
    after = run(10.0, motor_map, learn=False)
    print(f"mean |angle| without the map {before:.2f} deg, with it {after:.3f} deg")
