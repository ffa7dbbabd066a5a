use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { k }
        potential = k / 2 * u^2;
    }
}

fn main() {}
