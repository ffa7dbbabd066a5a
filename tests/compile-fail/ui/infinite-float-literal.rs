use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m }
        kinetic = m * 1e400 * dt(u)^2;
    }
}

fn main() {}
