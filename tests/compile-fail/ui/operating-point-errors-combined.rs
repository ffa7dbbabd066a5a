use model::lagrangian;

// Every mistake of an operating point is reported with the model's other mistakes.
lagrangian! {
    pub Tilted {
        coordinates { theta [rad], phi [rad] = 0.5 }
        parameters { m > 0, l > 0 }
        kinetic = m / 2 * l^2 * (dt(theta)^2 + dt(phi)^2);
        potential = k * theta^2;
        operating_point { theta = 0.1, m = 1, theta = 1 / 0.0, psi = t }
    }
}

fn main() {}
