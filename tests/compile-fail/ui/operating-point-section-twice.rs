use model::lagrangian;

lagrangian! {
    pub Tilted {
        coordinates { theta [rad], phi [rad] }
        parameters { m > 0, l > 0 }
        kinetic = m / 2 * l^2 * (dt(theta)^2 + dt(phi)^2);
        operating_point { theta = 0.1 }
        operating_point { phi = 0.2 }
    }
}

fn main() {}
