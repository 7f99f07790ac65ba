//! The robot interface: HAL calls become calls of `ces_runtime::robot::hal`, which act on the
//! backend the program runs under (simulation, recording or replay; docs/simulator.md).

use super::*;

impl Gen<'_> {
    pub(super) fn hal_value(
        &mut self,
        call: &HalCall,
        args: &[Expr],
        scope: Option<&FnScope>,
    ) -> Code {
        let mut prelude = String::new();
        let text = match call {
            HalCall::Sonar | HalCall::Image => {
                let which = if *call == HalCall::Sonar {
                    "sonar"
                } else {
                    "image"
                };
                let place = self.place(&args[0], scope, &mut prelude).text;
                format!("robot::hal::get_{which}(&mut {place})")
            }
            HalCall::Odometry => {
                let place = self.place(&args[0], scope, &mut prelude).at(Prec::Postfix);
                format!(
                    "{{ let odometry_ = robot::hal::get_odom(); {place}.rotation = odometry_.rotation; {place}.transl = odometry_.transl; }}"
                )
            }
            HalCall::Target(name) => {
                let place = self.place(&args[0], scope, &mut prelude).text;
                let value = cast_text(
                    code("target_", Prec::Postfix),
                    &Type::Double,
                    &args[0].ty,
                    self,
                )
                .text;
                format!("if let Some(target_) = robot::hal::get_target({name:?}) {{ {place} = {value}; }}")
            }
            HalCall::SetVel => {
                let (t, v) = (
                    self.value(&args[0], scope).text,
                    self.value(&args[1], scope).text,
                );
                format!("robot::hal::set_vel({t}, {v})")
            }
            HalCall::Horn => "robot::hal::horn()".to_string(),
            HalCall::Button => return code("robot::hal::get_button() as i32", Prec::Cast),
            HalCall::LoadData => self.load_data(args, scope, &mut prelude),
        };
        with_prelude(prelude, code(text, Prec::Postfix))
    }

    /// `LOAD_DATA(&data, &num_data, &min_x, &max_x, &min_y, &max_y)`: the records are copied,
    /// field by field of the names Table 4 uses, into an array of the program's own records.
    fn load_data(
        &mut self,
        args: &[Expr],
        scope: Option<&FnScope>,
        prelude: &mut String,
    ) -> String {
        let Type::Pointer(record) = &args[0].ty else {
            unreachable!("checked: a pointer to records")
        };
        let Type::Struct(id) = **record else {
            unreachable!("checked: records are structs")
        };
        let mut fill = String::new();
        for field in &self.structs()[id.0 as usize].fields {
            let name = rust_name(&field.name);
            let text = match (field.name.as_str(), &field.ty) {
                ("sensor_data", Type::Array(element, Some(n))) => format!(
                    "for (k_, v_) in r_.sensor_data.iter().take({n}).enumerate() {{ d_.sensor_data[k_] = *v_ as {}; }}",
                    self.ty(element)
                ),
                ("target", Type::Struct(t)) => self.structs()[t.0 as usize]
                    .fields
                    .iter()
                    .filter(|f| ["x", "y", "theta"].contains(&f.name.as_str()) && f.ty.is_arithmetic())
                    .map(|f| format!("d_.target.{0} = r_.target.{0} as {1};", f.name, self.ty(&f.ty)))
                    .collect(),
                (n, ty) if robot_record_field(n) && ty.is_arithmetic() => {
                    format!("d_.{name} = r_.{name} as {};", self.ty(ty))
                }
                _ => continue,
            };
            fill.push_str(&text);
        }
        let zero = self.zero(record);
        let data = self.place(&args[0], scope, prelude).text;
        let count = self.place(&args[1], scope, prelude).text;
        let count_ty = self.ty(&args[1].ty);
        let mut bounds = String::new();
        for (arg, field) in args[2..].iter().zip(["min_x", "max_x", "min_y", "max_y"]) {
            let place = self.place(arg, scope, prelude).text;
            let _ = write!(
                bounds,
                "{place} = dataset_.{field} as {};",
                self.ty(&arg.ty)
            );
        }
        format!(
            "{{ let dataset_ = robot::hal::load_data(); \
             let records_: Vec<_> = dataset_.records.iter().map(|r_| {{ let mut d_ = {zero}; {fill} d_ }}).collect(); \
             {count} = records_.len() as {count_ty}; \
             {data} = Box::leak(records_.into_boxed_slice()).as_mut_ptr(); {bounds} }}"
        )
    }

    /// The names `GET_TARGET` fills in anywhere in the program: a `<-` towards one of them
    /// trains only when the latest `GET_TARGET` had a label.
    pub(super) fn hal_target(&self, target: &Expr, scope: &FnScope) -> Option<String> {
        let name = self.variable_name(target, scope)?;
        let mut found = false;
        for body in self
            .program
            .functions
            .iter()
            .filter_map(|f| f.body.as_ref())
        {
            walk_stmts(&body.stmts, &mut |e| found |= fills_target(e, &name));
        }
        found.then_some(name)
    }
}

fn robot_record_field(name: &str) -> bool {
    ["new_episode_flag", "episode_num", "rotation", "transl"].contains(&name)
}

fn fills_target(e: &Expr, name: &str) -> bool {
    matches!(&e.kind, ExprKind::Hal(HalCall::Target(n), _) if n == name)
        || e.children().into_iter().any(|c| fills_target(c, name))
}
