use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m }
        kinetic = m / 2 * dot(dt(theta), dt(theta));
    }
}

fn main() {}
