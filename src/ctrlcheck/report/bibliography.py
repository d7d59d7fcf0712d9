"""Full entries of the publications the checks and specs cite by short name.

A report lists every entry whose short citation occurs in it (plus the spec's own
``references:``), so a reader can find each equation number's source.
"""

from __future__ import annotations

from collections.abc import Iterable

#: (how citations start, short citation, full entry)
ENTRIES: tuple[tuple[tuple[str, ...], str, str], ...] = (
    (("Alvarado, Campa & Ollervides",), "Alvarado, Campa & Ollervides",
     "O. Alvarado, R. Campa, J. Ollervides, \"Modelado y control de un mecanismo tipo péndulo "
     "invertido esférico\", División de Estudios de Posgrado e Investigación, Instituto "
     "Tecnológico de La Laguna, Torreón, México."),
    (("Pérez Méndez 2022",), "Pérez Méndez 2022",
     "G. Pérez Méndez, \"Algoritmos de control PID no lineal\", B.Eng. thesis (Mecatrónica), "
     "Benemérita Universidad Autónoma de Puebla, 2022; advisor F. Reyes Cortés."),
    (("Kelly, Santibáñez & Loría", "Kelly, Santibáñez, Loría", "Kelly et al."),
     "Kelly, Santibáñez & Loría 2005",
     "R. Kelly, V. Santibáñez, A. Loría, \"Control of Robot Manipulators in Joint Space\", "
     "Springer, London, 2005."),
    (("Khalil",), "Khalil 2002", "H. K. Khalil, \"Nonlinear Systems\", 3rd ed., Prentice Hall, "
     "Upper Saddle River, NJ, 2002."),
    (("Boyd et al.",), "Boyd et al. 1994",
     "S. Boyd, L. El Ghaoui, E. Feron, V. Balakrishnan, \"Linear Matrix Inequalities in System "
     "and Control Theory\", SIAM Studies in Applied Mathematics 15, SIAM, Philadelphia, 1994."),
    (("Tarbouriech",), "Tarbouriech et al. 2011",
     "S. Tarbouriech, G. Garcia, J. M. Gomes da Silva Jr., I. Queinnec, \"Stability and "
     "Stabilization of Linear Systems with Saturating Actuators\", Springer, London, 2011."),
)


def _title(entry: str) -> str:
    return entry.split('"')[1].lower() if entry.count('"') >= 2 else entry.lower()


def cited(texts: Iterable[str], *, listed: Iterable[str] = ()) -> list[tuple[str, str]]:
    """(short citation, full entry) of every publication cited in ``texts``, in `ENTRIES` order.

    Publications whose title already appears in ``listed`` (e.g. the spec's own
    ``references:``) are left out, so a report lists each work once.
    """
    blob = "\n".join(texts)
    have = "\n".join(listed).lower()
    return [(label, entry) for starts, label, entry in ENTRIES
            if any(s in blob for s in starts) and _title(entry) not in have]
