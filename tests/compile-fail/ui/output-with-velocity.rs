use model::lagrangian;

lagrangian! {
    pub Speedo {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2;
        outputs { speed = dt(u) }
    }
}

fn main() {}
