use model::lagrangian;

lagrangian! {
    pub Modulated {
        coordinates { u }
        parameters { m }
        excitation { x }
        kinetic = m * (1 + x) / 2 * dt(u)^2;
    }
}

fn main() {}
