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

/// Segment colours, one per segment in turn (Tableau 10).
pub const PALETTE: [Colour; 10] = [
    Colour::rgb(31, 119, 180),
    Colour::rgb(255, 127, 14),
    Colour::rgb(44, 160, 44),
    Colour::rgb(214, 39, 40),
    Colour::rgb(148, 103, 189),
    Colour::rgb(140, 86, 75),
    Colour::rgb(227, 119, 194),
    Colour::rgb(127, 127, 127),
    Colour::rgb(188, 189, 34),
    Colour::rgb(23, 190, 207),
];
