use model::lagrangian;

lagrangian! {
    pub Bounded {
        coordinates { u }
        parameters { m > 1 }
        kinetic = m / 2 * dt(u)^2;
    }
}

fn main() {}
