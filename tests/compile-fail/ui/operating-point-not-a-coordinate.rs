use model::lagrangian;

lagrangian! {
    pub Tilted {
        coordinates { theta [rad] }
        parameters { m > 0, l > 0 }
        excitation { x }
        let bob = [x + l * sin(theta), 0, l * cos(theta)];
        kinetic = m / 2 * dot(dt(bob), dt(bob));
        operating_point { l = 0.5, x = 0, bob = 1 }
    }
}

fn main() {}
