"""quadbake: bakes the trigonometric quadruped model of Bhatti et al. into glTF clips."""

__version__ = "0.1.0"
