use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2 + m * 4294967296 * 4294967296 * u;
    }
}

fn main() {}
