//! The three models of the case study and the one place that dispatches over them.
//!
//! [`ModelKind`] lists the models ([`ModelKind::ALL`]) with the name the command line uses;
//! [`CaseModel`] says how a helmet case becomes parameters and an operating point of each
//! model; [`ModelKind::visit`] calls a [`ModelVisitor`]'s generic method with the model's type
//! and dimensions. Every analysis that needs the concrete model goes through `visit`, so adding
//! a model means one `impl CaseModel` and one match arm here.

use nalgebra::SVector;

use crate::case::{Assumptions, CaseProperties};
use crate::helmet_study::StudyError;
use model::dynamic::DynModel;
use model::models::{HeadNeck4, HeadNeck6, ThetaH1};
use model::runtime::LinearSensitivity;
use model::Model;

/// Which model of the case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ModelKind {
    /// The 1-DOF theta_H model of Section III (what ONEEQ.FOR evaluates).
    OneDof,
    /// The 4-DOF HeadNeck4 model.
    FourDof,
    /// The 6-DOF HeadNeck6 model with lateral bending.
    SixDof,
}

impl ModelKind {
    /// Every model, in order of size: what the command line offers and the documents iterate.
    pub const ALL: [ModelKind; 3] = [ModelKind::OneDof, ModelKind::FourDof, ModelKind::SixDof];

    /// The name on the command line (`--model 1dof`).
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::OneDof => "1dof",
            ModelKind::FourDof => "4dof",
            ModelKind::SixDof => "6dof",
        }
    }

    /// The model named `name` (as [`ModelKind::name`] spells it), if any.
    pub fn from_name(name: &str) -> Option<ModelKind> {
        ModelKind::ALL.into_iter().find(|m| m.name() == name)
    }

    /// A one-line description (the command line's help for the value).
    pub fn describe(self) -> &'static str {
        match self {
            ModelKind::OneDof => "The 1-DOF theta_H model of Section III",
            ModelKind::FourDof => "The 4-DOF HeadNeck4 model",
            ModelKind::SixDof => "The 6-DOF HeadNeck6 model with lateral bending",
        }
    }

    /// The short label of tables and legends: `1-DOF`, `4-DOF`, `6-DOF`.
    pub fn label(self) -> &'static str {
        match self {
            ModelKind::OneDof => "1-DOF",
            ModelKind::FourDof => "4-DOF",
            ModelKind::SixDof => "6-DOF",
        }
    }

    /// The title of a section about the model.
    pub fn title(self) -> &'static str {
        match self {
            ModelKind::OneDof => "1-DOF theta_H",
            ModelKind::FourDof => "4-DOF HeadNeck4",
            ModelKind::SixDof => "6-DOF HeadNeck6 (lateral bending)",
        }
    }

    /// Calls `visitor` with this model's type and dimensions: the one dispatch over models.
    pub fn visit<V: ModelVisitor>(self, visitor: V) -> V::Output {
        match self {
            ModelKind::OneDof => visitor.visit::<ThetaH1, 1, 2, 3, { ThetaH1::PARAMETER_COUNT }>(),
            ModelKind::FourDof => {
                visitor.visit::<HeadNeck4, 4, 3, 6, { HeadNeck4::PARAMETER_COUNT }>()
            }
            ModelKind::SixDof => {
                visitor.visit::<HeadNeck6, 6, 3, 6, { HeadNeck6::PARAMETER_COUNT }>()
            }
        }
    }
}

/// A direction of base motion, in Table 5's frame (x face out, y to the left, z up).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// Fore-aft.
    X,
    /// Lateral.
    Y,
    /// Vertical.
    Z,
}

impl Axis {
    /// All three.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The name of the axis and of the models' excitation channel along it: `x`, `y`, `z`.
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    /// The axis named `name`, if any.
    pub fn from_name(name: &str) -> Option<Axis> {
        Axis::ALL.into_iter().find(|a| a.name() == name)
    }
}

/// Work to do with a concrete model; see [`ModelKind::visit`].
pub trait ModelVisitor {
    /// What the work returns.
    type Output;
    /// Does the work for model `M` with `N` coordinates, `C` excitation channels, `K`
    /// outputs and `P` parameters, whose linearization's parameter derivatives are generated
    /// (every case model opts in to `generate { sensitivities }`, so the sensitivity analyses
    /// and the fit dispatch here too).
    fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
        self,
    ) -> Self::Output
    where
        M: CaseModel<N, C, K> + LinearSensitivity<N, C, K, P>;
}

/// A model of the case study: how a helmet case becomes its parameters and operating point,
/// and which of its coordinates and outputs the study reads.
pub trait CaseModel<const N: usize, const C: usize, const K: usize>: Model<N, C, K> {
    /// Which model this is.
    const KIND: ModelKind;
    /// The head's flexion angle `theta_H`, whose response the thesis plots (Figures 3-4).
    const HEAD_FLEXION: usize;

    /// The parameters of a case with head flexion spring `beta_theta_h` (N·m/rad).
    fn parameters(p: &CaseProperties, beta_theta_h: f64, a: &Assumptions) -> Self::Parameters;

    /// The geometric operating point of a case.
    fn operating_point(p: &CaseProperties) -> SVector<f64, N>;

    /// The weights of the coordinates whose modal amplitude identifies head bobbing: the head's
    /// flexion relative to the neck, `theta_H - theta_N` (just `theta_H` without a neck).
    fn bobbing_weights() -> [f64; N];

    /// The excitation channel of base motion along `axis`, if the model has one.
    fn channel(axis: Axis) -> Option<usize>;

    /// The output of the head CG's position along `axis` (its second derivative over the base
    /// acceleration along the same axis is the head's transmissibility), if the model has one.
    fn head_output(axis: Axis) -> Option<usize>;
}

impl CaseModel<1, 2, 3> for ThetaH1 {
    const KIND: ModelKind = ModelKind::OneDof;
    const HEAD_FLEXION: usize = ThetaH1::Q_THETA_H;

    fn parameters(p: &CaseProperties, beta: f64, a: &Assumptions) -> Self::Parameters {
        p.theta_h1(beta, a)
    }

    fn operating_point(p: &CaseProperties) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(p.theta_h0)
    }

    fn bobbing_weights() -> [f64; 1] {
        let mut w = [0.0; 1];
        w[ThetaH1::Q_THETA_H] = 1.0;
        w
    }

    fn channel(axis: Axis) -> Option<usize> {
        match axis {
            Axis::X => Some(ThetaH1::CHANNEL_X),
            Axis::Z => Some(ThetaH1::CHANNEL_Z),
            Axis::Y => None,
        }
    }

    fn head_output(axis: Axis) -> Option<usize> {
        match axis {
            Axis::X => Some(ThetaH1::OUTPUT_HEAD_X),
            Axis::Z => Some(ThetaH1::OUTPUT_HEAD_Z),
            Axis::Y => None,
        }
    }
}

impl CaseModel<4, 3, 6> for HeadNeck4 {
    const KIND: ModelKind = ModelKind::FourDof;
    const HEAD_FLEXION: usize = HeadNeck4::Q_THETA_H;

    fn parameters(p: &CaseProperties, beta: f64, a: &Assumptions) -> Self::Parameters {
        p.head_neck4(beta, a)
    }

    fn operating_point(p: &CaseProperties) -> SVector<f64, 4> {
        p.operating_point()
    }

    fn bobbing_weights() -> [f64; 4] {
        let mut w = [0.0; 4];
        w[HeadNeck4::Q_THETA_H] = 1.0;
        w[HeadNeck4::Q_THETA_N] = -1.0;
        w
    }

    fn channel(axis: Axis) -> Option<usize> {
        match axis {
            Axis::X => Some(HeadNeck4::CHANNEL_X),
            Axis::Y => Some(HeadNeck4::CHANNEL_Y),
            Axis::Z => Some(HeadNeck4::CHANNEL_Z),
        }
    }

    fn head_output(axis: Axis) -> Option<usize> {
        match axis {
            Axis::X => Some(HeadNeck4::OUTPUT_HEAD_X),
            Axis::Y => Some(HeadNeck4::OUTPUT_HEAD_Y),
            Axis::Z => Some(HeadNeck4::OUTPUT_HEAD_Z),
        }
    }
}

impl CaseModel<6, 3, 6> for HeadNeck6 {
    const KIND: ModelKind = ModelKind::SixDof;
    const HEAD_FLEXION: usize = HeadNeck6::Q_THETA_H;

    fn parameters(p: &CaseProperties, beta: f64, a: &Assumptions) -> Self::Parameters {
        p.head_neck6(beta, a)
    }

    fn operating_point(p: &CaseProperties) -> SVector<f64, 6> {
        p.operating_point6()
    }

    fn bobbing_weights() -> [f64; 6] {
        let mut w = [0.0; 6];
        w[HeadNeck6::Q_THETA_H] = 1.0;
        w[HeadNeck6::Q_THETA_N] = -1.0;
        w
    }

    fn channel(axis: Axis) -> Option<usize> {
        match axis {
            Axis::X => Some(HeadNeck6::CHANNEL_X),
            Axis::Y => Some(HeadNeck6::CHANNEL_Y),
            Axis::Z => Some(HeadNeck6::CHANNEL_Z),
        }
    }

    fn head_output(axis: Axis) -> Option<usize> {
        match axis {
            Axis::X => Some(HeadNeck6::OUTPUT_HEAD_X),
            Axis::Y => Some(HeadNeck6::OUTPUT_HEAD_Y),
            Axis::Z => Some(HeadNeck6::OUTPUT_HEAD_Z),
        }
    }
}

impl ModelKind {
    /// The axes along which the model can be excited, in channel order.
    pub fn axes(self) -> Vec<Axis> {
        struct Axes;
        impl ModelVisitor for Axes {
            type Output = Vec<Axis>;
            fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
                self,
            ) -> Vec<Axis>
            where
                M: CaseModel<N, C, K>,
            {
                Axis::ALL
                    .into_iter()
                    .filter(|a| M::channel(*a).is_some())
                    .collect()
            }
        }
        self.visit(Axes)
    }

    /// The excitation axis a user named, or an error that lists the model's channels.
    pub fn axis_named(self, name: &str) -> Result<Axis, StudyError> {
        Axis::from_name(name)
            .filter(|a| self.axes().contains(a))
            .ok_or_else(|| StudyError::UnknownChannel {
                name: name.to_string(),
                model: self,
            })
    }
}

/// A helmet case's model as any tool sees it: the catalog model behind a [`ModelKind`], the
/// case's parameters in its declaration order, its geometric operating point, and the head
/// spring they were built with.
#[derive(Clone)]
pub struct CasePoint {
    /// The model (its compiled catalog entry).
    pub model: &'static dyn DynModel,
    /// The case's parameter values, declaration order, SI.
    pub parameters: Vec<f64>,
    /// The case's geometric operating point.
    pub q0: Vec<f64>,
    /// `beta_thetaH`, N·m/rad.
    pub beta: f64,
}

impl ModelKind {
    /// The catalog model behind this kind, as a [`DynModel`].
    pub fn dynamic(self) -> &'static dyn DynModel {
        struct Name;
        impl ModelVisitor for Name {
            type Output = &'static str;
            fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
                self,
            ) -> &'static str
            where
                M: CaseModel<N, C, K>,
            {
                M::NAME
            }
        }
        let name = self.visit(Name);
        match model::models::catalog::dynamic(name) {
            Some(m) => m,
            // every study model is a catalog model (tested below)
            None => unreachable!("{name} is a catalog model"),
        }
    }

    /// The case's parameters (spring `beta`, N·m/rad) and geometric operating point under this
    /// model.
    pub fn case_point(self, p: &CaseProperties, beta: f64, a: &Assumptions) -> CasePoint {
        struct Point<'a> {
            p: &'a CaseProperties,
            beta: f64,
            a: &'a Assumptions,
        }
        impl ModelVisitor for Point<'_> {
            type Output = (Vec<f64>, Vec<f64>);
            fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
                self,
            ) -> Self::Output
            where
                M: CaseModel<N, C, K>,
            {
                let params = M::parameters(self.p, self.beta, self.a);
                let mut values = vec![0.0; <M::Parameters as model::ParameterSet>::NAMES.len()];
                model::ParameterSet::write_values(&params, &mut values);
                (values, M::operating_point(self.p).as_slice().to_vec())
            }
        }
        let (parameters, q0) = self.visit(Point { p, beta, a });
        CasePoint {
            model: self.dynamic(),
            parameters,
            q0,
            beta,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_none() {
        for m in ModelKind::ALL {
            assert_eq!(ModelKind::from_name(m.name()), Some(m));
        }
        assert_eq!(ModelKind::from_name("2dof"), None);
    }

    /// The study's models are catalog models (`model::models::CATALOG`), whose snapshots,
    /// operation counts and benchmarks exist, with the same equations.
    #[test]
    fn every_study_model_is_in_the_catalog() {
        struct Entry;
        impl ModelVisitor for Entry {
            type Output = (&'static str, &'static str, usize);
            fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(
                self,
            ) -> Self::Output
            where
                M: CaseModel<N, C, K>,
            {
                (M::NAME, M::EQUATIONS, N)
            }
        }
        for m in ModelKind::ALL {
            let (name, equations, dof) = m.visit(Entry);
            let e = model::models::catalog::find(name)
                .unwrap_or_else(|| panic!("{name} (--model {}) is not in the catalog", m.name()));
            assert_eq!((e.equations, e.dof), (equations, dof), "{name}");
        }
    }

    #[test]
    fn every_model_has_a_head_output_per_channel() {
        struct Check;
        impl ModelVisitor for Check {
            type Output = ();
            fn visit<M, const N: usize, const C: usize, const K: usize, const P: usize>(self)
            where
                M: CaseModel<N, C, K>,
            {
                let mut channels = 0;
                for axis in Axis::ALL {
                    let (Some(c), Some(o)) = (M::channel(axis), M::head_output(axis)) else {
                        assert_eq!(M::channel(axis), M::head_output(axis), "{}", M::NAME);
                        continue;
                    };
                    channels += 1;
                    assert_eq!(M::CHANNELS[c], axis.name(), "{}", M::NAME);
                    assert_eq!(
                        M::OUTPUTS[o],
                        format!("head.{}", axis.name()),
                        "{}",
                        M::NAME
                    );
                }
                assert_eq!(channels, C, "{}: every channel is an axis", M::NAME);
                assert_eq!(M::COORDINATES[M::HEAD_FLEXION], "theta_h");
            }
        }
        for m in ModelKind::ALL {
            m.visit(Check);
            assert_eq!(m.axis_named("z"), Ok(Axis::Z));
            let e = m.axis_named("w").unwrap_err().to_string();
            assert!(e.contains("unknown excitation channel `w`"), "{e}");
        }
        let e = ModelKind::OneDof.axis_named("y").unwrap_err().to_string();
        assert!(e.ends_with("this model has x, z"), "{e}");
    }
}
