use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2 + m * u * (u - u)^(-1);
    }
}

fn main() {}
