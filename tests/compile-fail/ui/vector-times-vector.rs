use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m }
        let r = [sin(theta), 0, cos(theta)];
        kinetic = m / 2 * dt(r) * dt(r);
    }
}

fn main() {}
