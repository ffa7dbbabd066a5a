use model::lagrangian;

lagrangian! {
    pub Jerked {
        coordinates { u }
        parameters { m }
        excitation { x }
        kinetic = m / 2 * dt(u)^2 + m * dt(u) * dt(dt(x));
    }
}

fn main() {}
