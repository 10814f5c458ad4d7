"""The fixed benchmark cases: (name, model, zeta, gamma, family).

family: "quadratic" (Eq. 4, integrated by every method), "linear" (Eq. 9:
projlib's closed form vs the baselines' numerical integration) or "vacuum".
Cases marked [mpmath] match an entry of tests/reference/reference_values.json,
whose high-precision optimum is then the reference (and checks our own route).
"""
import projlib as pl


def _case(name, model, zeta=0.0, gamma=0.0, note=""):
    family = ("quadratic" if isinstance(model, pl.QuadraticAero) else
              "linear" if isinstance(model, pl.LinearAero) else "vacuum")
    return {"name": name, "model": model, "zeta": float(zeta), "gamma": float(gamma),
            "family": family, "note": note}


CASES = [
    _case("quad drag", pl.QuadraticAero(eps_d=1.0), note="drag alone"),
    _case("quad drag z-0.5", pl.QuadraticAero(eps_d=0.3), zeta=-0.5, note="drag, zeta < 0"),
    _case("quad lift", pl.QuadraticAero(eps_l=0.5), note="lift alone"),
    _case("quad both", pl.QuadraticAero(eps_d=0.5, eps_l=0.2), note="drag + lift"),
    _case("quad both z+0.1", pl.QuadraticAero(eps_d=0.5, eps_l=0.2), zeta=0.1,
          note="drag + lift, zeta > 0"),
    _case("quad both [mp]", pl.QuadraticAero(eps_d=1.2, eps_l=0.5), note="[mpmath] drag + lift"),
    _case("runup drag g0.6", pl.QuadraticAero(eps_d=0.3), zeta=-0.3, gamma=0.6,
          note="run-up + drag (shot put)"),
    _case("runup drag g0.5 [mp]", pl.QuadraticAero(eps_d=0.3), zeta=-0.3, gamma=0.5,
          note="[mpmath] run-up + drag"),
    _case("lin drag", pl.LinearAero(alpha=1.0), note="linearized, drag alone"),
    _case("lin both z-0.3", pl.LinearAero(alpha=0.4, beta=0.2), zeta=-0.3,
          note="linearized, drag + lift"),
    _case("lin both z-0.4 [mp]", pl.LinearAero(alpha=0.6, beta=0.4), zeta=-0.4,
          note="[mpmath] linearized"),
    _case("vac runup g1.6 [mp]", pl.Vacuum(), zeta=-0.3, gamma=1.6,
          note="[mpmath] vacuum run-up (long jump)"),
]
