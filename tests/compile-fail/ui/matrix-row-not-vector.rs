use model::lagrangian;

lagrangian! {
    pub Spinner {
        coordinates { phi }
        parameters { i }
        kinetic = dot([0, 0, dt(phi)], [[i, 0, 0], i, [0, 0, i]] * [0, 0, dt(phi)]) / 2;
    }
}

fn main() {}
