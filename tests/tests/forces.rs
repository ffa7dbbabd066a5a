//! Generalized forces (`forces { q: Q }`) enter the generated equations with their sign and
//! value: `r_i = d/dt(dL/dq'_i) - dL/dq_i + dD/dq'_i - Q_i`, so a positive force pushes its
//! coordinate forward, balances the spring at the static equilibrium, and its derivatives
//! enter the linearization as `K0 = ... - dQ/dq` and `C0 = ... - dQ/dq'`.

use model::analysis::statics::static_equilibrium;
use model::Base;
use nalgebra::SVector;

model::lagrangian! {
    /// A mass on a spring, pushed by a constant force `f0` and braked by a viscous force
    /// written as a generalized force (not as a dissipation function).
    pub PushedSpring {
        coordinates { x [m] }
        parameters { m [kg] > 0, k [N / m] > 0, f0 [N], c [N * s / m] >= 0 }
        kinetic = m / 2 * dt(x)^2;
        potential = k / 2 * x^2;
        forces { x: f0 - c * dt(x) }
    }
}

model::lagrangian! {
    /// A pendulum whose bob is pushed by a horizontal force `f`: by virtual work its
    /// generalized force on the angle is `Q = f d(bob.x)/d(theta) = f l cos(theta)`, a torque.
    pub PushedPendulum {
        coordinates { theta [rad] }
        parameters { m [kg] > 0, l [m] > 0, g [m / s^2] >= 0, f [N] }
        let bob = [l * sin(theta), 0, -l * cos(theta)];
        kinetic = m / 2 * dot(dt(bob), dt(bob));
        potential = m * g * bob.z;
        forces { theta: f * l * cos(theta) }
    }
}

type V1 = SVector<f64, 1>;

fn spring() -> PushedSpringParameters {
    PushedSpringParameters {
        m: 2.0,
        k: 50.0,
        f0: 3.0,
        c: 0.4,
    }
}

fn pendulum() -> PushedPendulumParameters {
    PushedPendulumParameters {
        m: 1.5,
        l: 0.8,
        g: 9.81,
        f: 4.0,
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

#[test]
fn a_constant_force_moves_the_spring_to_f0_over_k() {
    let p = spring();
    let at_rest = Base::<0>::at_rest();
    let zero = V1::zeros();
    // The residual is k x - f0 at rest: negative where the force is not yet balanced.
    let r = PushedSpring::residual(&p, &zero, &zero, &zero, &at_rest);
    assert!(close(r[0], -p.f0), "r(0) = {}", r[0]);
    let x_eq = V1::new(p.f0 / p.k);
    let r = PushedSpring::residual(&p, &x_eq, &zero, &zero, &at_rest);
    assert!(r[0].abs() < 1e-15, "r(f0/k) = {}", r[0]);
    // Newton on the generated statics finds the same point.
    let eq = static_equilibrium::<PushedSpring, 1, 0, 0>(&p, zero).unwrap();
    assert!(close(eq.q[0], p.f0 / p.k), "x = {}", eq.q[0]);
    // Released at x = 0, the force accelerates the mass forward at f0 / m.
    let a = PushedSpring::accelerations(&p, &zero, &zero, &at_rest).unwrap();
    assert!(close(a[0], p.f0 / p.m), "x'' = {}", a[0]);
    // A negative force pushes the other way.
    let back = PushedSpringParameters { f0: -p.f0, ..p };
    let eq = static_equilibrium::<PushedSpring, 1, 0, 0>(&back, zero).unwrap();
    assert!(close(eq.q[0], -p.f0 / p.k), "x = {}", eq.q[0]);
}

#[test]
fn a_velocity_dependent_force_is_damping_in_the_residual_and_the_linearization() {
    let p = spring();
    let at_rest = Base::<0>::at_rest();
    let (x, v, acc) = (V1::new(0.01), V1::new(0.5), V1::new(-0.2));
    let r = PushedSpring::residual(&p, &x, &v, &acc, &at_rest);
    let expected = p.m * acc[0] + p.k * x[0] - p.f0 + p.c * v[0];
    assert!(close(r[0], expected), "r = {} vs {expected}", r[0]);
    // The accelerations solve it: m x'' = f0 - c x' - k x.
    let a = PushedSpring::accelerations(&p, &x, &v, &at_rest).unwrap();
    assert!(
        close(a[0], (p.f0 - p.c * v[0] - p.k * x[0]) / p.m),
        "{}",
        a[0]
    );
    // Linearization: M0 = m, C0 = -dQ/dx' = c, K0 = k - dQ/dx = k, r0 = k x0 - f0.
    let lin = PushedSpring::linearize(&p, &x);
    assert!(close(lin.m0[(0, 0)], p.m));
    assert!(close(lin.c0[(0, 0)], p.c), "C0 = {}", lin.c0[(0, 0)]);
    assert!(close(lin.k0[(0, 0)], p.k), "K0 = {}", lin.k0[(0, 0)]);
    assert!(close(lin.r0[0], p.k * x[0] - p.f0), "r0 = {}", lin.r0[0]);
}

#[test]
fn a_torque_on_a_rotational_coordinate_tilts_the_pendulum_to_atan_f_over_m_g() {
    let p = pendulum();
    let at_rest = Base::<0>::at_rest();
    let zero = V1::zeros();
    // Hanging straight down, the push gives r = -f l: a forward (positive) torque.
    let r = PushedPendulum::residual(&p, &zero, &zero, &zero, &at_rest);
    assert!(close(r[0], -p.f * p.l), "r(0) = {}", r[0]);
    let a = PushedPendulum::accelerations(&p, &zero, &zero, &at_rest).unwrap();
    assert!(close(a[0], p.f / (p.m * p.l)), "theta'' = {}", a[0]);
    // Equilibrium: m g l sin(theta) = f l cos(theta), tan(theta) = f / (m g).
    let expected = (p.f / (p.m * p.g)).atan();
    let eq = static_equilibrium::<PushedPendulum, 1, 0, 0>(&p, zero).unwrap();
    assert!(
        close(eq.q[0], expected),
        "theta = {} vs {expected}",
        eq.q[0]
    );
    // The force's derivative stiffens it there: K0 = m g l cos + f l sin (= -dQ/dtheta + ...).
    let lin = PushedPendulum::linearize(&p, &eq.q);
    let (s, c) = expected.sin_cos();
    let k0 = p.m * p.g * p.l * c + p.f * p.l * s;
    assert!(close(lin.k0[(0, 0)], k0), "K0 = {} vs {k0}", lin.k0[(0, 0)]);
    assert!(lin.r0[0].abs() < 1e-12, "r0 = {}", lin.r0[0]);
    // Pushed the other way, it tilts the other way.
    let back = PushedPendulumParameters { f: -p.f, ..p };
    let eq = static_equilibrium::<PushedPendulum, 1, 0, 0>(&back, zero).unwrap();
    assert!(close(eq.q[0], -expected), "theta = {}", eq.q[0]);
}

#[test]
fn the_force_does_work_at_the_rate_of_the_energy_change() {
    // Power balance along a trajectory: d(T + V)/dt = Q x' (the force is the only
    // non-conservative term). Checked at a state through the residual: with x'' from
    // `accelerations`, m x' x'' + k x x' = (f0 - c x') x'.
    let p = spring();
    let at_rest = Base::<0>::at_rest();
    let (x, v) = (V1::new(-0.03), V1::new(0.7));
    let a = PushedSpring::accelerations(&p, &x, &v, &at_rest).unwrap();
    let energy_rate = p.m * v[0] * a[0] + p.k * x[0] * v[0];
    let power = (p.f0 - p.c * v[0]) * v[0];
    assert!(close(energy_rate, power), "{energy_rate} vs {power}");
    let e = PushedSpring::energy(&p, &x, &v, &at_rest);
    assert!(close(e.kinetic, p.m / 2.0 * v[0] * v[0]));
    assert!(close(e.potential, p.k / 2.0 * x[0] * x[0]));
}
