"""The core, on plain floats: validation, limits, the landing result and the ODE engine.

validate.py checks parameters, limits.py holds every range and tolerance,
landing.py the internal result of every flight solver (Landing, Status),
variational.py the equations of motion (Eq. 4's structure) and their
variational equations built from a model's acceleration, and ode.py the
generic integration (compiled DOP853, landing located on the accepted steps)
that every model without a closed form runs on.  Nothing here knows a
particular model, a figure or a lesson.
"""
