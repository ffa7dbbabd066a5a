use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m, g }
        let r = [sin(theta), 0, cos(theta)];
        kinetic = m / 2 * dt(theta)^2;
        potential = m * g * r.w;
    }
}

fn main() {}
