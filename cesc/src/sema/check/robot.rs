//! The robot application interface of the paper's programs (Sections 4 and 5): `GET_SONAR`,
//! `GET_ODOM`, `GET_IMAGE`, `GET_TARGET`, `SET_VEL`, `HORN`, `GET_BUTTON` and `LOAD_DATA`.
//! They are builtins of `.ces` files (a program's own function of the same name wins), typed
//! here by what they fill in, and provided by `ces_runtime::robot` (docs/simulator.md).

use super::*;

/// The fields `LOAD_DATA` fills in each record, as Table 4 names them.
pub(super) const RECORD_FIELDS: [&str; 6] = [
    "new_episode_flag",
    "episode_num",
    "sensor_data",
    "rotation",
    "transl",
    "target",
];

impl Checker<'_> {
    /// A HAL call, or `None` if `name` is not one (or the program defines it itself).
    pub(super) fn hal_call(
        &mut self,
        name: &ast::Name,
        args: &[ast::Expr],
        span: Span,
    ) -> Option<Checked<Expr>> {
        if !self.ces || self.lookup(&name.text).is_some() {
            return None;
        }
        let (call, count) = match &*name.text {
            "GET_SONAR" => (HalCall::Sonar, 1),
            "GET_IMAGE" => (HalCall::Image, 1),
            "GET_ODOM" => (HalCall::Odometry, 1),
            "GET_TARGET" => (HalCall::Target(String::new()), 1),
            "SET_VEL" => (HalCall::SetVel, 2),
            "HORN" => (HalCall::Horn, 0),
            "GET_BUTTON" => (HalCall::Button, 0),
            "LOAD_DATA" => (HalCall::LoadData, 6),
            _ => return None,
        };
        Some(self.hal_call_checked(call, count, name, args, span))
    }

    fn hal_call_checked(
        &mut self,
        mut call: HalCall,
        count: usize,
        name: &ast::Name,
        args: &[ast::Expr],
        span: Span,
    ) -> Checked<Expr> {
        if !self.arity_ok(&name.text, args, count, count, span) {
            return None;
        }
        let mut checked = Vec::new();
        let ty = match &call {
            HalCall::Sonar | HalCall::Image => {
                let n = if call == HalCall::Sonar { 24 } else { 300 };
                let place = self.hal_place(&args[0], false)?;
                if place.ty != Type::Array(Box::new(Type::Float), Some(n)) {
                    return self.hal_mismatch(&place, &format!("a `float[{n}]` array"), name);
                }
                checked.push(place);
                Type::Void
            }
            HalCall::Odometry => {
                let place = self.hal_place(&args[0], true)?;
                if !self.has_float_fields(&place.ty, &["rotation", "transl"]) {
                    return self.hal_mismatch(
                        &place,
                        "`&` of a struct with float fields `rotation` and `transl`",
                        name,
                    );
                }
                checked.push(place);
                Type::Void
            }
            HalCall::Target(_) => {
                let place = self.hal_place(&args[0], true)?;
                if !(place.ty.is_arithmetic()) {
                    return self.hal_mismatch(&place, "`&` of a number variable", name);
                }
                call = HalCall::Target(self.place_name(&place));
                checked.push(place);
                Type::Void
            }
            HalCall::SetVel => {
                for arg in args {
                    let v = self.rvalue(arg)?;
                    checked.push(self.assign_convert(v, &Type::Double, "argument")?);
                }
                Type::Void
            }
            HalCall::Horn => Type::Void,
            HalCall::Button => INT,
            HalCall::LoadData => {
                let data = self.hal_place(&args[0], true)?;
                let record_ok = match &data.ty {
                    Type::Pointer(t) => match &**t {
                        Type::Struct(id) => {
                            let fields = &self.structs[id.0 as usize].fields;
                            RECORD_FIELDS
                                .iter()
                                .any(|f| fields.iter().any(|g| g.name == *f))
                        }
                        _ => false,
                    },
                    _ => false,
                };
                if !record_ok {
                    return self.hal_mismatch(
                        &data,
                        "`&` of a pointer to records with Table 4's fields (new_episode_flag, episode_num, sensor_data, rotation, transl, target)",
                        name,
                    );
                }
                checked.push(data);
                let count = self.hal_place(&args[1], true)?;
                if !count.ty.is_integer() {
                    return self.hal_mismatch(&count, "`&` of an int", name);
                }
                checked.push(count);
                for arg in &args[2..] {
                    let bound = self.hal_place(arg, true)?;
                    if !bound.ty.is_floating() {
                        return self.hal_mismatch(&bound, "`&` of a float", name);
                    }
                    checked.push(bound);
                }
                Type::Void
            }
        };
        if let Some(ctx) = &self.func {
            let id = ctx.id;
            self.functions[id.0 as usize].uses_robot = true;
        }
        Some(Expr {
            kind: ExprKind::Hal(call, checked),
            ty,
            span,
        })
    }

    /// The place a HAL call fills in: `&v` (or the array itself) for what it writes.
    fn hal_place(&mut self, arg: &ast::Expr, by_address: bool) -> Checked<Expr> {
        let inner = match (&arg.kind, by_address) {
            (ast::ExprKind::Unary(UnaryOp::AddrOf, inner), true) => inner,
            _ => arg,
        };
        let place = self.expr(inner)?;
        if !is_lvalue(&place) {
            self.error(
                "E0392",
                "the robot interface fills in a variable: pass one",
                arg.span,
                "not a variable",
            );
            return None;
        }
        self.mark_mutated(&place, false);
        Some(place)
    }

    fn has_float_fields(&self, ty: &Type, names: &[&str]) -> bool {
        let Type::Struct(id) = ty else { return false };
        let fields = &self.structs[id.0 as usize].fields;
        names
            .iter()
            .all(|n| fields.iter().any(|f| f.name == *n && f.ty == Type::Float))
    }

    fn hal_mismatch(&mut self, place: &Expr, expected: &str, name: &ast::Name) -> Checked<Expr> {
        let shown = self.show(&place.ty);
        self.error(
            "E0391",
            format!("`{}` needs {expected}, not `{shown}`", name.text),
            place.span,
            format!("this is `{shown}`"),
        );
        None
    }
}
