use model::lagrangian;

lagrangian! {
    pub Cubic {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2 + m * dt(u)^3;
    }
}

fn main() {}
