import matplotlib

matplotlib.use("Agg")  # tests only; the notebooks keep the inline backend

import numpy as np  # noqa: E402

from urr2rru.figures import mechanism as figures_mechanism  # noqa: E402
from urr2rru.figures import position as figures_position  # noqa: E402
from urr2rru.geometry import base_points  # noqa: E402
from urr2rru.position.examples import table2_analysis  # noqa: E402


def test_figure5_panels_and_caption():
    fig = figures_position.figure5(table2_analysis())
    assert "Fig. 5" in fig._suptitle.get_text()
    assert "urr2rru." not in fig._suptitle.get_text()
    assert len(fig.axes) == 4
    for ax in fig.axes:
        assert ax.get_xlabel() == "X [mm]"
        assert "Z [mm]" in ax.get_zlabel()


def test_draw_mechanism_draws_the_model(design):
    import matplotlib.pyplot as plt
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    sol = figures_mechanism.draw_mechanism(ax, 0.1, -0.2, 550.0, design)
    # every branch polyline starts at its base joint and ends at its platform joint
    lines = [np.array(line.get_data_3d()).T for line in ax.get_lines()]
    B = base_points(design)
    for i in range(4):
        assert any(len(p) == 3 and np.allclose(p[0], B[i]) and np.allclose(p[2], sol.platform[i])
                   for p in lines)
    plt.close(fig)


def test_figure_mechanism_caption():
    fig = figures_mechanism.figure_mechanism()
    title = fig.axes[0].get_title()
    assert title.startswith("Figs. 1, 2, 4 ")
    assert "urr2rru." not in title  # the book's caption names the function
