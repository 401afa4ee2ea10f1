# conda / mamba and Binder (repo2docker reads this file at the repository root).
#   conda env create -f environment.yml && conda activate graphics-transforms
#   jupyter lab notebooks/
# Kept in step with pyproject.toml by tests/test_environment.py.
# VTK/pyvista come from PyPI (the pip section): those wheels render off screen
# through EGL, which is what the tests check; apt.txt adds the Mesa libraries on Binder.
name: graphics-transforms
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - numpy>=1.24
  - ipywidgets>=8.1
  - ipyevents>=2.0
  - matplotlib>=3.7
  - jupyterlab>=4.2
  - ipykernel>=6.29
  - notebook>=7.2
  - anywidget>=0.9
  - pytest>=8
  - hypothesis>=6.100
  - scipy>=1.11
  - nbval>=0.11
  - pytest-xdist>=3.5
  - pyyaml>=6
  - nbgrader>=0.9.5
  - colour-science>=0.4.4
  - anywidget>=0.9
  - jupyterhub>=5.3
  - psutil>=5.9
  - pip:
      - pyvista[jupyter]>=0.44
      - k3d>=3.2
      - playwright>=1.45
      - jupyter-book>=1.0.4,<2
      - jupyter-server-mathjax>=0.2.6
      - -e .
