profile: ideal
