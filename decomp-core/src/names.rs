//! One spelling per option value: the names that `Display` writes, `FromStr` and serde read,
//! the command line offers and results record, defined once per enum.

/// Implements, for a fieldless enum, `ALL`, `as_str`, `about`, `Display`, `FromStr` and serde
/// as the name string. Each variant lists its name, the other spellings read as it, and a
/// one-line description (shown by `--help`).
macro_rules! named_enum {
    ($ty:ident, $kind:literal, { $($variant:ident => $name:literal $(| $alias:literal)*, $about:literal;)+ }) => {
        impl $ty {
            /// Every value, in declaration order.
            pub const ALL: [$ty; [$($name),+].len()] = [$($ty::$variant),+];

            /// The value's one spelling: what `Display` writes, `FromStr` reads, the command
            /// line offers and results record.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$variant => $name,)+
                }
            }

            /// A one-line description of the value (for `--help`).
            pub fn about(self) -> &'static str {
                match self {
                    $($ty::$variant => $about,)+
                }
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl std::str::FromStr for $ty {
            type Err = $crate::Error;

            /// Parses [`Self::as_str`] (and older spellings).
            fn from_str(s: &str) -> $crate::Result<Self> {
                match s {
                    $($name $(| $alias)* => Ok($ty::$variant),)+
                    _ => Err($crate::Error::UnknownName {
                        kind: $kind,
                        name: s.to_string(),
                        expected: [$($name),+].join(", "),
                    }),
                }
            }
        }

        impl serde::Serialize for $ty {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.as_str())
            }
        }

        impl<'de> serde::Deserialize<'de> for $ty {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let s = <std::borrow::Cow<'de, str>>::deserialize(d)?;
                s.parse().map_err(serde::de::Error::custom)
            }
        }
    };
}

pub(crate) use named_enum;

#[cfg(test)]
mod tests {
    use crate::{Alignment, Anchors, StopRule, Strategy, Termination};

    /// Every value's name reads back as the value, in `FromStr` and in serde, and serde writes
    /// the name.
    fn round_trips<T>(all: &[T])
    where
        T: std::fmt::Display
            + std::str::FromStr<Err = crate::Error>
            + serde::Serialize
            + serde::de::DeserializeOwned
            + PartialEq
            + std::fmt::Debug
            + Copy,
    {
        for &v in all {
            let name = v.to_string();
            assert_eq!(name.parse::<T>().unwrap(), v);
            let json = serde_json::to_string(&v).unwrap();
            assert_eq!(json, format!("\"{name}\""));
            assert_eq!(serde_json::from_str::<T>(&json).unwrap(), v);
        }
    }

    #[test]
    fn every_enum_has_one_spelling() {
        round_trips(&Strategy::ALL);
        round_trips(&Alignment::ALL);
        round_trips(&Anchors::ALL);
        round_trips(&Termination::ALL);
        round_trips(&[
            StopRule::Crossing,
            StopRule::Band,
            StopRule::WITHIN,
            StopRule::Within(2.5),
        ]);
        assert_eq!(StopRule::Within(2.5).to_string(), "within:2.5");
        assert_eq!("within".parse::<StopRule>().unwrap(), StopRule::WITHIN);
        assert_eq!(
            "arc-length".parse::<Alignment>().unwrap(),
            Alignment::ArcLength
        );
        let e = "sideways".parse::<Strategy>().unwrap_err().to_string();
        assert!(e.contains("paper, refined, optimal"), "{e}");
        assert!("within:-1".parse::<StopRule>().is_err());
    }
}
