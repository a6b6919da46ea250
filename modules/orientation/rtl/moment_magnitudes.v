// The first step of the word-length truncation (Fang et al. 2017, section IV.A): |m10|, |m01|
// (unsigned, so -2^(MW-1) fits) and the bit length of |m10| OR |m01|, the leading zeros both
// share. Combinational; the orientation units register its outputs.
`default_nettype none
module moment_magnitudes #(
    parameter integer MW = 21,
    parameter integer LW = $clog2(MW + 1)
) (
    input  wire signed [MW-1:0] m10,
    input  wire signed [MW-1:0] m01,
    output wire        [MW-1:0] abs10,
    output wire        [MW-1:0] abs01,
    output reg         [LW-1:0] used
);
    assign abs10 = m10[MW-1] ? -m10 : m10;
    assign abs01 = m01[MW-1] ? -m01 : m01;
    wire [MW-1:0] both = abs10 | abs01;
    integer b;
    always @* begin
        used = 0;
        for (b = 0; b < MW; b = b + 1)
            if (both[b]) used = b[LW-1:0] + 1'b1;
    end
endmodule
`default_nettype wire
