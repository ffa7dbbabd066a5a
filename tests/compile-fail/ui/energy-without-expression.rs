use model::lagrangian;

lagrangian! {
    pub Empty {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2;
        potential = ;
    }
}

fn main() {}
