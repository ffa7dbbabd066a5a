use model::lagrangian;

lagrangian! {
    pub Jerky {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2 + m * dt(u) * dt(dt(dt(u)));
    }
}

fn main() {}
