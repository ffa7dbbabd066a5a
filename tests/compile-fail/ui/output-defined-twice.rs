use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2;
        outputs { position = u, position = 2 * u }
    }
}

fn main() {}
