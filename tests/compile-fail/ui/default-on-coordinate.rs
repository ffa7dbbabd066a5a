use model::lagrangian;

lagrangian! {
    pub Shifted {
        coordinates { u = 1 }
        parameters { m > 0 }
        kinetic = m / 2 * dt(u)^2;
    }
}

fn main() {}
