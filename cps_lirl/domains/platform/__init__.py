"""Platform (Masson, Ranchod and Konidaris 2016): run, hop or leap across three platforms, past two enemies.

The standard small benchmark of parameterised-action RL (PDQN, MP-DQN, HyAR), here a Gymnasium
re-implementation of Bester's gym-platform with its constants and dynamics, exposed natively in the
parameterised-view contract (:class:`cps_lirl.domains.base.ParameterisedEnv`) so the same baselines act on it:

* ``env``: the simulator (:class:`Platform`, :class:`Enemy`, :class:`Player`) and :class:`PlatformEnv`;
* ``options``: the env's options, validated by the CLI.
"""
