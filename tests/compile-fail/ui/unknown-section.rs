use model::lagrangian;

lagrangian! {
    pub Typo {
        coordinates { u }
        parameters { m }
        kinetik = m / 2 * dt(u)^2;
    }
}

fn main() {}
