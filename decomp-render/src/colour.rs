//! Colours: 8-bit sRGB with an opacity.

/// An sRGB colour with an opacity in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Colour {
    /// Red, 0..=255.
    pub r: u8,
    /// Green, 0..=255.
    pub g: u8,
    /// Blue, 0..=255.
    pub b: u8,
    /// Opacity: 1 opaque, 0 invisible.
    pub alpha: f32,
}

impl Colour {
    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Colour {
            r,
            g,
            b,
            alpha: 1.0,
        }
    }

    /// The same colour with opacity `alpha` (clamped to [0, 1]).
    pub fn with_alpha(self, alpha: f32) -> Self {
        Colour {
            alpha: alpha.clamp(0.0, 1.0),
            ..self
        }
    }

    /// `#RRGGBB`, as SVG writes it.
    pub fn hex(self) -> String {
        format!("#{:02X}{:02X}{:02X}", self.r, self.g, self.b)
    }
}

/// Black.
pub const BLACK: Colour = Colour::rgb(0, 0, 0);
/// White.
pub const WHITE: Colour = Colour::rgb(255, 255, 255);

/// Segment colours, one per segment in turn: the palette of Okabe and Ito (2008), chosen to stay
/// distinguishable for readers with any common colour-vision deficiency (its yellow, too pale
/// for a thin line on white, left out; its black last).
pub const PALETTE: [Colour; 7] = [
    Colour::rgb(0, 114, 178),
    Colour::rgb(230, 159, 0),
    Colour::rgb(0, 158, 115),
    Colour::rgb(213, 94, 0),
    Colour::rgb(86, 180, 233),
    Colour::rgb(204, 121, 167),
    Colour::rgb(0, 0, 0),
];
