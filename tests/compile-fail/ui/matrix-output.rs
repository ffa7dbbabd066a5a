use model::lagrangian;

lagrangian! {
    pub Spinner {
        coordinates { phi }
        parameters { i }
        kinetic = i / 2 * dt(phi)^2;
        outputs { orientation = rot_z(phi) }
    }
}

fn main() {}
