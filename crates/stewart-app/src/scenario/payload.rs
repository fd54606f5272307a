//! `[payload]`: the true payload on the platform, as the model's payload
//! body scaled to the file's mass ([`Geometry::payload_scaled_to`]), with
//! the file's centre of mass and inertia where it gives them.

use std::path::Path;

use anyhow::Result;
use nalgebra::{Matrix3, Vector3};
use stewart_model::geometry::Geometry;

use super::checks::bad;
use super::file::PayloadSection;

/// Largest payload a scenario may carry [kg].
pub const MAX_PAYLOAD: f64 = 2000.0;

/// Sets `geometry`'s payload to the file's (the model's own when the file
/// has none).
pub(super) fn apply(
    p: &Path,
    geometry: &mut Geometry,
    payload: Option<&PayloadSection>,
) -> Result<()> {
    let Some(payload) = payload else {
        return Ok(());
    };
    let mass = payload.mass_kg;
    if !(mass.is_finite() && (0.0..=MAX_PAYLOAD).contains(&mass)) {
        return Err(bad(p, "payload.mass_kg", mass, "must be within 0…2000 kg"));
    }
    geometry.payload = geometry
        .payload_scaled_to(mass)
        .map_err(|e| bad(p, "payload.mass_kg", mass, &e.to_string()))?;
    if let Some(com) = payload.com_mm {
        if com.iter().any(|v| !v.is_finite() || v.abs() > 2000.0) {
            return Err(bad(
                p,
                "payload.com_mm",
                format!("{com:?}"),
                "must be finite and within ±2000 mm",
            ));
        }
        geometry.payload.center_of_mass = Vector3::from(com) * 1e-3;
    }
    if let Some(i) = payload.inertia_kg_m2 {
        geometry.payload.inertia_at_com = inertia(p, i)?;
    }
    Ok(())
}

/// The controller's rated model: the model file's rig `model` with its
/// payload body scaled to `rated_payload_kg` [kg] (the model's own payload
/// when absent).
pub(super) fn rated(p: &Path, model: &Geometry, rated_payload_kg: Option<f64>) -> Result<Geometry> {
    let Some(mass) = rated_payload_kg else {
        return Ok(model.clone());
    };
    if !(mass.is_finite() && (0.0..=MAX_PAYLOAD).contains(&mass)) {
        return Err(bad(
            p,
            "controller.rated_payload_kg",
            mass,
            "must be within 0…2000 kg",
        ));
    }
    let mut rated = model.clone();
    rated.payload = model
        .payload_scaled_to(mass)
        .map_err(|e| bad(p, "controller.rated_payload_kg", mass, &e.to_string()))?;
    Ok(rated)
}

/// `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` as a tensor, when it is a physical one
/// (positive principal moments obeying the triangle inequality).
fn inertia(p: &Path, i: [f64; 6]) -> Result<Matrix3<f64>> {
    let [ixx, iyy, izz, ixy, ixz, iyz] = i;
    let tensor = Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
    let eig = tensor.symmetric_eigenvalues();
    let (a, b, c) = (eig[0], eig[1], eig[2]);
    if eig.iter().any(|e| !e.is_finite() || *e <= 0.0) || a + b < c || a + c < b || b + c < a {
        return Err(bad(
            p,
            "payload.inertia_kg_m2",
            format!("{i:?}"),
            "not a physical inertia tensor",
        ));
    }
    Ok(tensor)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ModelSource;

    fn section(mass_kg: f64) -> PayloadSection {
        PayloadSection {
            mass_kg,
            com_mm: None,
            inertia_kg_m2: None,
        }
    }

    #[test]
    fn the_mass_scales_the_models_payload_and_bad_values_are_named() {
        let rated = ModelSource::default().load().unwrap();
        let p = Path::new("s.toml");
        let mut g = rated.clone();
        apply(p, &mut g, Some(&section(250.0))).unwrap();
        assert_eq!(g.payload, rated.payload_scaled_to(250.0).unwrap());
        let mut g = rated.clone();
        apply(p, &mut g, None).unwrap();
        assert_eq!(g, rated);
        // The controller's rated model: declared, checked, the model's by default.
        assert_eq!(super::rated(p, &rated, None).unwrap(), rated);
        let light = super::rated(p, &rated, Some(350.0)).unwrap();
        assert_eq!(light.payload, rated.payload_scaled_to(350.0).unwrap());
        assert_eq!(
            super::rated(p, &rated, Some(0.0)).unwrap().payload.mass,
            0.0
        );
        let e = super::rated(p, &rated, Some(f64::NAN))
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "s.toml: field `controller.rated_payload_kg` = NaN: must be within 0…2000 kg"
        );
        let e = apply(p, &mut g, Some(&section(2500.0)))
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "s.toml: field `payload.mass_kg` = 2500: must be within 0…2000 kg"
        );
        let mut bare = rated.clone();
        bare.payload = stewart_model::inertia::MassProperties::zero();
        let e = apply(p, &mut bare, Some(&section(100.0)))
            .unwrap_err()
            .to_string();
        assert!(e.contains("no payload body to scale to 100 kg"), "{e}");
        let flat = PayloadSection {
            inertia_kg_m2: Some([1.0, 1.0, 5.0, 0.0, 0.0, 0.0]),
            ..section(100.0)
        };
        let e = apply(p, &mut g, Some(&flat)).unwrap_err().to_string();
        assert!(e.contains("field `payload.inertia_kg_m2`"), "{e}");
        let far = PayloadSection {
            com_mm: Some([0.0, f64::NAN, 0.0]),
            ..section(100.0)
        };
        let e = apply(p, &mut g, Some(&far)).unwrap_err().to_string();
        assert!(e.contains("field `payload.com_mm`"), "{e}");
    }
}
